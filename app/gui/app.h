// The sculptkit window: GLFW + Dear ImGui front end over the headless state in app/ui.
#pragma once
#include <Eigen/Core>
#include <chrono>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/gui/file_popup.h"
#include "app/gui/pose_panel.h"
#include "app/gui/symmetry_panel.h"
#include "app/gui/gl_mesh_view.h"
#include "app/gui/transfer_window.h"
#include "app/ui/autosave.h"
#include "app/ui/brush_controller.h"
#include "app/ui/camera.h"
#include "app/ui/commands.h"
#include "app/ui/document_session.h"
#include "app/ui/live_resolve.h"
#include "app/ui/live_tool.h"
#include "app/ui/recent_files.h"
#include "app/ui/split_prompt.h"
#include "app/ui/unsaved_prompt.h"
#include "core/geometry/raycast.h"
#include "core/io/io.h"

struct GLFWwindow;

namespace sk::gui {

// Fixed layout: the tool panel on the left, the status bar along the bottom (window pixels).
inline constexpr float kPanelWidth = 300.f;
inline constexpr float kStatusHeight = 26.f;

struct AppOptions {
  std::string file;             // open at start ("" = bundled sample)
  int width = 1280, height = 800;
  std::string screenshot;       // render, write this PNG, exit
  std::string sample;           // "arm" (default) or "sphere:N" when no file is given
  std::string sculpt;           // make this sculpt active at start ("" = rest)
  std::string view;             // start view: "front" (default), "side" or "top"
  bool print_stats = false;     // frame/solve timing summary on exit
  double autosave_seconds = 60; // recovery-copy interval while the document changes
  bool list_shortcuts = false;  // print the command table's key chords and exit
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
  void poll_workers();
  void handle_viewport_input();
  void handle_shortcuts();
  void paint_dab(double mx, double my, bool first);
  void update_picking();
  // The shape the viewport shows (tool preview, else the session's display shape): a reference to
  // stored positions, or to `scratch` filled with a blend only when a partial weight needs one.
  const Positions& shown_positions(Positions& scratch) const;
  struct FramebufferScale {
    int width = 0, height = 0, window_height = 0;
    double scale = 1.0;  // framebuffer pixels per window pixel
  };
  FramebufferScale framebuffer_scale() const;
  // GL viewport + scissor on the window-pixel columns [x, x + w) of the viewport area, `trim`
  // framebuffer pixels narrower on the right, with the backdrop drawn in it.
  void place_viewport(const FramebufferScale& fb, double x, double w, int trim) const;
  void render_viewports();
  void render_transfer_viewports();
  void frame_view();
  // The glTF node showing document vertex `v` ("" unless the document is a scene of several parts).
  std::string part_of_vertex(int v) const;
  void report_stroke();
  void autosave_tick(bool force);
  double now_s() const;
  bool working() const;  // a solve, transfer, stroke or capture needs frames without input
  bool key_tapped(int key) const;  // pressed this frame (even if released)

  // app_commands.cpp: the command table's actions
  void bind_commands();

  // app_document.cpp: documents, files, tools and selection edits
  void set_document(Document doc, const std::string& note);
  void open_file(const std::string& path);
  bool save_to(const std::string& path, bool overwrite_ok);
  void saved(const std::string& path, const std::vector<std::string>& warnings);  // after a write
  void save();
  bool can_save_in_place() const;  // has a path, and its format keeps every sculpt
  void request(const ui::PendingAction& action);
  void perform(const ui::PendingAction& action);
  void on_file_chosen(const FileChoice& choice);
  void on_transfer_accepted(TransferWindow::Accepted accepted);
  void start_tool(ui::ToolKind kind);
  void note_solve_request();
  void apply_tool();
  void apply_in_pose();
  void cancel_tool();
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
  void draw_menu(const char* title, ui::Menu menu);
  void draw_help_menu();
  void draw_tool_panel();
  void draw_brush_section();
  void draw_tool_section(ui::ToolKind kind);
  void draw_sculpt_list();
  void draw_parts_panel();
  // The part commands act on the part under the cursor (which becomes the panel's picked row),
  // else on the picked row.
  void pick_part_under_cursor();
  void report_parts();  // status line: the hidden and the locked parts
  void draw_status_bar();
  void draw_brush_cursor();
  void draw_dialogs();
  void draw_recovery_offer();
  void draw_new_sculpt_popup(PartMask& scope);
  void draw_parts_rows();
  void draw_unsaved_prompt();
  void draw_split_prompt();  // "Split instances" / "Cancel" for a save SplitPrompt holds

  AppOptions options_;
  GLFWwindow* window_ = nullptr;
  std::unique_ptr<render::MeshPrograms> programs_;
  std::string shader_dir_;
  ui::CommandSet commands_;

  std::unique_ptr<ui::DocumentSession> session_;
  std::unique_ptr<GlMeshView> view_;
  std::unique_ptr<RayCaster> picker_;
  std::uint64_t picker_shape_version_ = 0, picker_preview_version_ = 0;
  ui::OrbitCamera camera_;
  int num_quads_ = 0;  // of the open document (counted once in set_document)

  // viewport rectangle in window pixels (origin top-left)
  double vp_x_ = 0, vp_y_ = 0, vp_w_ = 1, vp_h_ = 1;

  // brush and viewport gestures
  ui::BrushController brush_;
  bool painting_ = false, navigating_ = false;
  std::string stroke_part_;  // the scene part (glTF node) the current stroke started on
  std::optional<RayHit> hover_hit_;
  int nav_button_ = -1;
  bool nav_alt_ = false;
  double last_mouse_x_ = 0, last_mouse_y_ = 0;

  // tools
  ui::LiveTool tool_;
  ui::ToolSettings settings_;
  ui::LiveResolve live_resolve_;
  std::uint64_t preview_version_ = 0;
  std::deque<double> solve_ms_history_, latency_ms_history_;
  std::chrono::steady_clock::time_point last_request_time_;
  bool request_pending_latency_ = false;

  // display
  render::DrawOptions draw_;
  bool heat_map_ = false;
  int picked_part_ = 0;  // the Parts panel's row the part commands act on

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
  ui::SplitPrompt split_;
  bool split_popup_pending_ = false;
  FilePopup files_;
  SymmetryPanel symmetry_;
  PosePanel pose_;
  bool quit_ = false;

  // autosave / recovery
  std::string recovery_path_;
  ui::AutosaveClock autosave_;
  bool offer_recovery_ = false;

  // transfer
  TransferWindow transfer_;
  std::optional<TransferWindow::Accepted> accepted_transfer_;

  // run
  std::vector<std::pair<int, int>> key_presses_;  // (key, mods) since the last frame
  std::vector<std::pair<int, int>> frame_keys_;   // the presses this frame handles
  int frame_index_ = 0;
  int input_events_ = 0, quiet_frames_ = 0;
  static constexpr int kSettleFrames = 3;
  static constexpr double kIdleWakeSeconds = 1.0;
  std::vector<double> frame_interval_history_;
  std::chrono::steady_clock::time_point start_time_;
};

}  // namespace sk::gui
