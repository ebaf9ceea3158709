// The sculptkit window: GLFW + Dear ImGui front end over the headless state in app/ui.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "app/gui/dialogs.h"
#include "app/gui/file_popup.h"
#include "app/gui/parts_panel.h"
#include "app/gui/pose_panel.h"
#include "app/gui/sculpt_list_panel.h"
#include "app/gui/status_bar.h"
#include "app/gui/tool_panel.h"
#include "app/gui/transfer_window.h"
#include "app/gui/viewport.h"
#include "app/ui/autosave.h"
#include "app/ui/commands.h"
#include "app/ui/document_session.h"
#include "app/ui/frame_stats.h"
#include "app/ui/key_queue.h"
#include "app/ui/live_tool.h"
#include "app/ui/recent_files.h"
#include "app/ui/stroke.h"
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
  void on_input() { stats_.on_input(); }

 private:
  // app.cpp: lifecycle, frame, input, viewport
  void init_window();
  void frame();
  void poll_workers();
  void handle_viewport_input();
  void handle_shortcuts();
  // The shape the viewport shows (tool preview, else the session's display shape): a reference to
  // stored positions, or to `scratch` filled with a blend only when a partial weight needs one.
  const Positions& shown_positions(Positions& scratch) const;
  // The tool preview or the posed mesh the viewport shows instead of the session's shape.
  const Positions* shown_preview() const;
  void frame_view();
  // The glTF node showing document vertex `v` ("" unless the document is a scene of several parts).
  std::string part_of_vertex(int v) const;
  void report_stroke();
  void autosave_tick(bool force);
  bool working() const;  // a solve, transfer, stroke or capture needs frames without input
  // For the panels and dialogs: whether a key was pressed this frame (even if released).
  KeyTapped key_tapped() const {
    return [this](int key) { return keys_.tapped(key); };
  }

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
  void on_unsaved_answer(const ui::PromptOutcome& outcome);
  void on_split_answer(ui::SplitChoice choice);
  void on_file_chosen(const FileChoice& choice);
  void on_transfer_accepted(TransferWindow::Accepted accepted);
  void start_tool(ui::ToolKind kind);
  void note_solve_request() { stats_.solve_requested(); }
  void apply_tool();
  void apply_in_pose();
  void cancel_tool();
  void undo();
  void redo();
  void select_all(bool on);
  void grow(bool grow_it);
  void invert();
  void select_connected_under_cursor();
  void show_error(const std::string& message) { dialogs_.show_error(message); }
  void status(const std::string& message) { status_.say(message); }

  // app_panels.cpp: the window's layout of the panels, menus, brush cursor and dialogs
  void draw_ui();
  void draw_menu_bar();
  void draw_menu(const char* title, ui::Menu menu);
  void draw_help_menu();
  void draw_tools_window();
  void draw_brush_cursor();
  void draw_dialogs();

  AppOptions options_;
  GLFWwindow* window_ = nullptr;
  ui::CommandSet commands_;
  ui::KeyQueue keys_;
  ui::FrameStats stats_;
  bool quit_ = false;

  std::unique_ptr<ui::DocumentSession> session_;
  std::unique_ptr<Viewport> viewport_;  // made with the GL context
  ui::Stroke stroke_;
  ui::LiveTool tool_;

  // panels and dialogs
  ToolPanel tool_panel_;
  SculptListPanel sculpt_list_;
  PartsPanel parts_panel_;
  PosePanel pose_;
  StatusBar status_;
  Dialogs dialogs_;
  FilePopup files_;
  TransferWindow transfer_;

  // files
  ui::RecentFiles recent_;
  ui::RecoveryFile recovery_;
};

}  // namespace sk::gui
