// The sculptkit window: GLFW + Dear ImGui front end over the headless state in app/ui.
#pragma once
#include <Eigen/Core>
#include <array>
#include <chrono>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/ui/autosave.h"
#include "app/ui/camera.h"
#include "app/ui/document_session.h"
#include "app/ui/file_browser.h"
#include "app/gui/gl_mesh_view.h"
#include "core/io/io.h"
#include "app/ui/live_tool.h"
#include "core/geometry/raycast.h"
#include "app/ui/recent_files.h"
#include "core/mesh/selection_ops.h"
#include "app/ui/transfer_dialog.h"
#include "app/ui/unsaved_prompt.h"

struct GLFWwindow;

namespace sk::gui {

// Fixed layout: the tool panel on the left, the status bar along the bottom (window pixels).
inline constexpr float kPanelWidth = 300.f;
inline constexpr float kStatusHeight = 26.f;

// Column-major float copy of `m`, as GL wants it.
inline std::array<float, 16> to_gl(const Eigen::Matrix4d& m) {
  std::array<float, 16> out;
  Eigen::Map<Eigen::Matrix4f>(out.data()) = m.cast<float>();
  return out;
}

struct AppOptions {
  std::string file;             // open at start ("" = bundled sample)
  int width = 1280, height = 800;
  std::string screenshot;       // render, write this PNG, exit
  std::string sample;           // "arm" (default) or "sphere:N" when no file is given
  std::string sculpt;           // make this sculpt active at start ("" = rest)
  std::string view;             // start view: "front" (default), "side" or "top"
  bool print_stats = false;     // frame/solve timing summary on exit
  std::string executable;
};

class App {
 public:
  explicit App(AppOptions options);
  ~App();
  int run();

  // GLFW callbacks land here.
  void on_drop(const std::vector<std::string>& paths);
  // Key presses are queued from the GLFW callback so a press and release within one frame
  // (fast typists, xdotool) still triggers its shortcut.
  void on_key(int key, int action, int mods);
  void on_input() { ++input_events_; }

 private:
  // app.cpp: lifecycle, frame, input, viewport
  void init_window();
  void frame();
  void handle_viewport_input();
  void handle_shortcuts();
  void paint_dab(double mx, double my, bool first);
  void update_picking();
  // The shape the viewport shows (tool preview, else the session's display shape): a reference to
  // stored positions, or to `scratch` filled with a blend only when a partial weight needs one.
  const Positions& shown_positions(Positions& scratch) const;
  bool transfer_previewing() const;  // the transfer dialog shows its side-by-side preview
  struct FramebufferScale {
    int width = 0, height = 0, window_height = 0;
    double scale = 1.0;  // framebuffer pixels per window pixel
  };
  FramebufferScale framebuffer_scale() const;
  // GL viewport + scissor on the window-pixel columns [x, x + w) of the viewport area, `trim`
  // framebuffer pixels narrower on the right, with the backdrop drawn in it.
  void place_viewport(const FramebufferScale& fb, double x, double w, int trim) const;
  void render_viewports();
  void frame_view();
  void autosave_tick(bool force);
  double now_s() const;
  bool working() const;  // a solve, transfer, stroke or capture needs frames without input

  // app_document.cpp: documents and files
  void set_document(Document doc, const std::string& note);
  void open_file(const std::string& path);
  bool save_to(const std::string& path, bool overwrite_ok);
  void save();
  bool can_save_in_place() const;  // has a path, and its format keeps every sculpt
  void request(const ui::PendingAction& action);
  void perform(const ui::PendingAction& action);
  void start_tool(ui::ToolKind kind);
  void apply_tool();
  void cancel_tool();
  void request_live_solve();
  void undo();
  void redo();
  void select_all(bool on);
  void grow(bool grow_it);
  void invert();
  void select_connected_under_cursor();
  void show_error(const std::string& message);
  void status(const std::string& message);

  // app_panels.cpp: ImGui
  void draw_ui();
  void draw_menu_bar();
  void draw_tool_panel();
  void draw_sculpt_list();
  void draw_status_bar();
  void draw_brush_cursor();
  void draw_dialogs();
  void draw_file_browser();
  void draw_export_options();

  // app_transfer.cpp
  void open_transfer_dialog();
  void draw_transfer_dialog();
  void sync_transfer_preview();
  void draw_transfer_viewports();

  AppOptions options_;
  GLFWwindow* window_ = nullptr;
  std::unique_ptr<render::MeshPrograms> programs_;
  std::string shader_dir_;

  std::unique_ptr<ui::DocumentSession> session_;
  std::unique_ptr<GlMeshView> view_;
  std::unique_ptr<RayCaster> picker_;
  std::uint64_t picker_shape_version_ = 0, picker_preview_version_ = 0;
  ui::OrbitCamera camera_;
  int num_quads_ = 0;  // of the open document (counted once in set_document)

  // viewport rectangle in window pixels (origin top-left)
  double vp_x_ = 0, vp_y_ = 0, vp_w_ = 1, vp_h_ = 1;

  // brush
  double brush_radius_px_ = 40, brush_strength_ = 0.6;
  Falloff brush_falloff_ = Falloff::smooth;
  bool symmetry_ = false;
  int symmetry_axis_ = 0;
  std::vector<int> mirror_;
  int mirror_axis_built_ = -1;
  bool painting_ = false, navigating_ = false;
  bool selection_changed_by_dab_ = false;
  double last_dab_x_ = -1e9, last_dab_y_ = -1e9;
  std::optional<RayHit> hover_hit_;
  int nav_button_ = -1;
  bool nav_alt_ = false;
  double last_mouse_x_ = 0, last_mouse_y_ = 0;

  // tools
  ui::LiveTool tool_;
  ui::ToolSettings settings_;
  std::uint64_t preview_version_ = 0;
  std::deque<double> solve_ms_history_, latency_ms_history_;
  std::chrono::steady_clock::time_point last_request_time_;
  bool request_pending_latency_ = false;

  // display
  render::DrawOptions draw_;
  bool heat_map_ = false;

  // status
  std::string status_;
  double frame_work_ms_ = 0;
  std::vector<double> frame_history_;
  std::string error_message_;
  bool error_popup_pending_ = false;

  // files
  ui::RecentFiles recent_;
  ui::UnsavedPrompt unsaved_;
  bool prompt_popup_pending_ = false;
  enum class BrowseFor { none, open, save_as, transfer_source, transfer_target, transfer_sculpt_obj };
  BrowseFor browse_for_ = BrowseFor::none;
  ui::FileBrowser browser_{{".gltf", ".glb", ".obj"}};
  bool browser_popup_pending_ = false;
  std::string browser_error_;
  SaveOptions export_options_;
  bool export_glb_ = true;
  bool quit_ = false;

  // autosave / recovery
  std::string recovery_path_;
  ui::AutosaveClock autosave_;
  bool offer_recovery_ = false;

  // transfer
  std::unique_ptr<ui::TransferDialog> transfer_;
  bool transfer_open_ = false;
  std::unique_ptr<GlMeshView> transfer_source_view_, transfer_target_view_;
  int transfer_view_step_ = -1;
  Eigen::Matrix4d transfer_align_ = Eigen::Matrix4d::Identity();
  bool transfer_view_heat_ = false;
  std::optional<std::pair<Document, std::vector<Sculpt>>> accepted_transfer_;

  // run
  std::vector<std::pair<int, int>> key_presses_;  // (key, mods) since the last frame
  std::vector<std::pair<int, int>> frame_keys_;   // the presses this frame handles
  bool key_tapped(int key) const;                  // pressed this frame (even if released)
  int frame_index_ = 0;
  int input_events_ = 0, quiet_frames_ = 0;
  static constexpr int kSettleFrames = 3;
  static constexpr double kIdleWakeSeconds = 1.0;
  std::vector<double> frame_interval_history_;
  std::chrono::steady_clock::time_point start_time_;
};

}  // namespace sk::gui
