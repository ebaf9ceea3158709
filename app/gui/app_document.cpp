// Documents, files, tools and selection edits of the app. Selection edits only edit: the frame
// re-solves a live tool once for whatever changed the selection (ui::LiveResolve).
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "app/gui/app.h"
#include "core/io/io.h"
#include "core/io/recovery.h"

namespace sk::gui {

void App::set_document(Document doc, const std::string& note) {
  tool_.cancel();
  tool_.set_document(doc.topology, doc.rest);
  for (const std::string& w : doc.warnings) status("warning: " + w);
  session_ = std::make_unique<ui::DocumentSession>(std::move(doc));
  stroke_.forget_mesh();
  parts_panel_.reset();
  sculpt_list_.reset();
  pose_.reset(session_->document());
  viewport_->forget_mesh();
  viewport_->shown_changed();
  viewport_->camera().set_preset(ui::ViewPreset::front);
  frame_view();
  recovery_.mark_clean(*session_, stats_.seconds());
  const Topology& t = *session_->document().topology;
  status_.set_document(t);
  char line[256];
  std::snprintf(line, sizeof line, "%s%s: %d vertices, %d polygons, %zu sculpts", note.c_str(),
                session_->document().path.empty() ? "sample" : session_->document().path.c_str(),
                t.num_vertices(), t.num_faces(), session_->document().sculpts.size());
  status(line);
}

void App::open_file(const std::string& path) {
  try {
    const auto started = std::chrono::steady_clock::now();
    Document doc = load_document(path);
    stats_.opened(path, started, std::chrono::steady_clock::now());
    recent_.add(path);
    set_document(std::move(doc), "opened ");
  } catch (const std::exception& e) {
    recent_.remove(path);
    show_error(e.what());
  }
}

// The app's edits come from a painted selection: instances of a shared mesh edited differently
// are not written as one of them; the split prompt asks first (on_split_answer).
bool App::save_to(const std::string& path, bool overwrite_ok) {
  std::optional<std::vector<std::string>> warnings;
  try {
    SaveOptions options = files_.export_options();
    options.allow_overwrite_input = overwrite_ok;
    warnings = dialogs_.save(session_->document(), path, options);
  } catch (const std::exception& e) {
    show_error(e.what());
    return false;
  }
  if (!warnings) {
    status(dialogs_.split().pending()->question);  // the log keeps what the modal asks
    return false;
  }
  saved(path, *warnings);
  return true;
}

void App::saved(const std::string& path, const std::vector<std::string>& warnings) {
  session_->mark_saved(path);
  recent_.add(path);
  recovery_.mark_clean(*session_, stats_.seconds());
  recovery_.remove();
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
  if (dialogs_.request(action, session_ && session_->modified())) perform(action);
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
      if (auto& accepted = dialogs_.accepted_transfer()) {
        auto [target, sculpts] = std::move(*accepted);
        accepted.reset();
        set_document(std::move(target), "transfer target ");
        const std::string m = session_->add_sculpts(std::move(sculpts), "Transfer sculpts");
        if (!m.empty()) show_error(m);
        autosave_tick(true);
      }
      break;
    case ui::PendingAction::restore_recovery:
      try {
        RecoveryState r = read_recovery(recovery_.path());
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

void App::on_unsaved_answer(const ui::PromptOutcome& outcome) {
  if (outcome.action) {
    const Document& doc = session_->document();
    const bool in_place = can_save_in_place();
    if (!outcome.save_first) perform(*outcome.action);
    else if (in_place && save_to(doc.path, true)) perform(*outcome.action);
    else if (!in_place) save();  // Save As; the user repeats the action afterwards
  }
  if (!outcome.action) dialogs_.accepted_transfer().reset();
}

void App::on_split_answer(ui::SplitChoice choice) {
  ui::SplitPrompt& split = dialogs_.split();
  const std::string path = split.pending() ? split.pending()->path : "";
  try {
    if (auto warnings = split.resolve(choice, session_->document())) saved(path, *warnings);
    else status("not saved: the instances stay shared, the edit is kept");
  } catch (const std::exception& e) {
    show_error(e.what());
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
    dialogs_.accepted_transfer() = std::move(accepted);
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
  tool_.request(kind, pose_.posed() ? *pose_.posed() : session_->active_positions(), selection,
                tool_panel_.settings());
  tool_panel_.requested(*session_);
  note_solve_request();
  status(std::string(ui::tool_name(kind)) + " solving…");
}

void App::apply_tool() {
  if (tool_.kind() == ui::ToolKind::none) return;
  // Commit the newest result: wait for the solve of the last dab if it is still running.
  tool_.wait();
  if (tool_.poll()) viewport_->shown_changed();
  if (!tool_.preview()) {
    tool_.cancel();
    return;
  }
  if (pose_.posed()) return apply_in_pose();
  const std::string label = std::string(ui::tool_name(tool_.kind()));
  const std::string m = session_->set_sculpt_positions(session_->active_sculpt(), *tool_.preview(), label);
  tool_.cancel();
  viewport_->shown_changed();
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
  viewport_->shown_changed();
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
  viewport_->shown_changed();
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
  if (!stroke_.hover()) {
    status("select connected: hover over the part first");
    return;
  }
  VertexWeights w = session_->selection();
  select_connected(w, *session_->document().topology, stroke_.hover()->vertex);
  session_->set_selection(std::move(w), "Select connected");
}

}  // namespace sk::gui
