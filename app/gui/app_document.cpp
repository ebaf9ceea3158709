// Documents, files, tools and selection edits of the app. Selection edits only edit: the frame
// re-solves a live tool once for whatever changed the selection (ui::LiveResolve).
#include <cstdio>
#include <filesystem>

#include "app/gui/app.h"
#include "core/io/io.h"
#include "core/io/recovery.h"

namespace sk::gui {

void App::status(const std::string& message) {
  status_ = message;
  std::printf("sculptkit: %s\n", message.c_str());
  std::fflush(stdout);
}

void App::show_error(const std::string& message) {
  error_message_ = message;
  error_popup_pending_ = true;
  std::fprintf(stderr, "sculptkit: error: %s\n", message.c_str());
}

void App::set_document(Document doc, const std::string& note) {
  tool_.cancel();
  tool_.set_document(doc.topology, doc.rest);
  for (const std::string& w : doc.warnings) status("warning: " + w);
  session_ = std::make_unique<ui::DocumentSession>(std::move(doc));
  picker_.reset();
  picked_part_ = 0;
  brush_.forget_mesh();
  symmetry_.reset();
  pose_.reset(session_->document());
  view_->sync = {};
  ++preview_version_;
  camera_.set_preset(ui::ViewPreset::front);
  frame_view();
  autosave_.mark_clean(now_s(), session_->recovery_state_id());
  const Topology& t = *session_->document().topology;
  num_quads_ = t.num_quads();
  char line[256];
  std::snprintf(line, sizeof line, "%s%s: %d vertices, %d polygons, %zu sculpts", note.c_str(),
                session_->document().path.empty() ? "sample" : session_->document().path.c_str(),
                t.num_vertices(), t.num_faces(), session_->document().sculpts.size());
  status(line);
}

void App::open_file(const std::string& path) {
  try {
    Document doc = load_document(path);
    recent_.add(path);
    set_document(std::move(doc), "opened ");
  } catch (const std::exception& e) {
    recent_.remove(path);
    show_error(e.what());
  }
}

// The app's edits come from a painted selection: instances of a shared mesh edited differently
// are not written as one of them; split_ asks first (draw_split_prompt).
bool App::save_to(const std::string& path, bool overwrite_ok) {
  std::optional<std::vector<std::string>> warnings;
  try {
    SaveOptions options = files_.export_options();
    options.allow_overwrite_input = overwrite_ok;
    warnings = split_.save(session_->document(), path, options);
  } catch (const std::exception& e) {
    show_error(e.what());
    return false;
  }
  if (!warnings) {
    status(split_.pending()->question);  // the log keeps what the modal asks
    split_popup_pending_ = true;
    return false;
  }
  saved(path, *warnings);
  return true;
}

void App::saved(const std::string& path, const std::vector<std::string>& warnings) {
  session_->mark_saved(path);
  recent_.add(path);
  autosave_.mark_clean(now_s(), session_->recovery_state_id());
  std::error_code ec;
  std::filesystem::remove(recovery_path_, ec);
  status("saved " + path);
  for (const std::string& w : warnings) status("warning: " + w);  // the status bar keeps the last
}

bool App::can_save_in_place() const {
  const Document& doc = session_->document();
  // OBJ holds only one shape: a document with sculpts is saved as glTF (Save As).
  const bool obj_loses_sculpts = doc.format == FileFormat::obj && !doc.sculpts.empty();
  return !doc.path.empty() && !obj_loses_sculpts;
}

void App::save() {
  if (!can_save_in_place()) {
    files_.open(FilePurpose::save_as);
    return;
  }
  save_to(session_->document().path, true);
}

void App::request(const ui::PendingAction& action) {
  if (unsaved_.request(action, session_ && session_->modified())) perform(action);
  else prompt_popup_pending_ = true;
}

void App::perform(const ui::PendingAction& action) {
  switch (action.kind) {
    case ui::PendingAction::quit: quit_ = true; break;
    case ui::PendingAction::open_file:
      if (action.path.empty()) {
        files_.open(FilePurpose::open);
      } else {
        open_file(action.path);
      }
      break;
    case ui::PendingAction::new_document:
      if (accepted_transfer_) {
        auto [target, sculpts] = std::move(*accepted_transfer_);
        accepted_transfer_.reset();
        set_document(std::move(target), "transfer target ");
        const std::string m = session_->add_sculpts(std::move(sculpts), "Transfer sculpts");
        if (!m.empty()) show_error(m);
        autosave_tick(true);
      }
      break;
    case ui::PendingAction::restore_recovery:
      try {
        RecoveryState r = read_recovery(recovery_path_);
        const std::string origin = r.document.path;
        set_document(std::move(r.document), "restored ");
        session_->restore_parts(std::move(r.parts));
        // The recovered state is unsaved work: Save must ask where (the original may differ).
        session_->set_selection(r.selection, "Restore selection");
        session_->set_active_sculpt(r.active_sculpt);
        status("restored unsaved work of " + (origin.empty() ? std::string("the sample") : origin));
      } catch (const std::exception& e) {
        show_error(e.what());
      }
      break;
  }
}

void App::on_file_chosen(const FileChoice& choice) {
  switch (choice.purpose) {
    case FilePurpose::open: open_file(choice.path); break;
    case FilePurpose::save_as: save_to(choice.path, choice.path == session_->document().path); break;
    default: transfer_.set_file(choice); break;
  }
}

void App::on_transfer_accepted(TransferWindow::Accepted accepted) {
  status("accepted " + std::to_string(accepted.second.size()) + " transferred sculpts");
  if (accepted.first.topology == session_->document().topology && accepted.first.rest == session_->document().rest) {
    if (auto m = session_->add_sculpts(std::move(accepted.second), "Transfer sculpts"); !m.empty()) show_error(m);
    else autosave_tick(true);
  } else {
    accepted_transfer_ = std::move(accepted);
    request({ui::PendingAction::new_document, ""});
  }
}

void App::start_tool(ui::ToolKind kind) {
  if (session_->active_sculpt() < 0 && !pose_.posed()) {
    show_error("choose a sculpt first: " + std::string(ui::tool_name(kind)) +
               " edits the active sculpt, never the rest shape");
    return;
  }
  const VertexWeights selection = session_->tool_selection();
  if (selection.maxCoeff() <= 0) {
    show_error("paint a selection first: " + std::string(ui::tool_name(kind)) +
               " changes only the selected vertices on shown, unlocked parts carrying the sculpt");
    return;
  }
  if (tool_.kind() != kind) tool_.cancel();
  if (pose_.playing()) pose_.toggle_play();  // the tool edits the pose it started on
  tool_.request(kind, pose_.posed() ? *pose_.posed() : session_->active_positions(), selection, settings_);
  live_resolve_.requested(*session_);
  note_solve_request();
  status(std::string(ui::tool_name(kind)) + " solving…");
}

void App::note_solve_request() {
  last_request_time_ = std::chrono::steady_clock::now();
  request_pending_latency_ = true;
}

void App::apply_tool() {
  if (tool_.kind() == ui::ToolKind::none) return;
  // Commit the newest result: wait for the solve of the last dab if it is still running.
  tool_.wait();
  if (tool_.poll()) ++preview_version_;
  if (!tool_.preview()) {
    tool_.cancel();
    return;
  }
  if (pose_.posed()) return apply_in_pose();
  const std::string label = std::string(ui::tool_name(tool_.kind()));
  const std::string m = session_->set_sculpt_positions(session_->active_sculpt(), *tool_.preview(), label);
  tool_.cancel();
  ++preview_version_;
  if (!m.empty()) {
    show_error(m);
    return;
  }
  status(label + " applied to " + session_->document().sculpts[session_->active_sculpt()].name);
  autosave_tick(true);
}

// In pose, the tool's result becomes a rest-space corrective appended to the document.
void App::apply_in_pose() {
  std::string report;
  const std::string m = pose_.apply(*session_, *tool_.preview(), report);
  tool_.cancel();
  ++preview_version_;
  if (!m.empty()) {
    show_error(m);
    return;
  }
  status(report);
  autosave_tick(true);
}

void App::cancel_tool() {
  if (tool_.kind() == ui::ToolKind::none) return;
  tool_.cancel();
  ++preview_version_;
  status("tool cancelled");
}

void App::undo() {
  if (tool_.kind() != ui::ToolKind::none) cancel_tool();
  if (!session_->history().can_undo()) return;
  status("undo " + session_->history().undo_label());
  session_->undo();
}

void App::redo() {
  if (tool_.kind() != ui::ToolKind::none) cancel_tool();
  if (!session_->history().can_redo()) return;
  status("redo " + session_->history().redo_label());
  session_->redo();
}

void App::select_all(bool on) {
  session_->set_selection(on ? VertexWeights::Ones(session_->num_vertices())
                             : VertexWeights::Zero(session_->num_vertices()),
                          on ? "Select all" : "Clear selection");
}

void App::grow(bool grow_it) {
  VertexWeights w = session_->selection();
  if (grow_it) grow_selection(w, *session_->document().topology);
  else shrink_selection(w, *session_->document().topology);
  session_->set_selection(std::move(w), grow_it ? "Grow selection" : "Shrink selection");
}

void App::invert() {
  VertexWeights w = session_->selection();
  invert_selection(w);
  session_->set_selection(std::move(w), "Invert selection");
}

void App::select_connected_under_cursor() {
  if (!hover_hit_) {
    status("select connected: hover over the part first");
    return;
  }
  VertexWeights w = session_->selection();
  select_connected(w, *session_->document().topology, hover_hit_->vertex);
  session_->set_selection(std::move(w), "Select connected");
}

}  // namespace sk::gui
