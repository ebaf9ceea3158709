// The window's layout: menu bar, the Tools window (tool panel and sculpt list), the Parts and
// Pose windows, status bar, brush cursor and dialogs.
#include <imgui.h>

#include "app/gui/app.h"
#include "app/gui/widgets.h"

namespace sk::gui {

void App::draw_ui() {
  const ImGuiIO& io = ImGui::GetIO();
  draw_menu_bar();
  draw_tools_window();
  parts_panel_.draw(*session_, commands_, io.DisplaySize.x - 10, io.DisplaySize.y - kStatusHeight - 10);
  pose_.draw(*session_, io.DisplaySize.x, ImGui::GetFrameHeight(), tool_.kind() != ui::ToolKind::none,
             [this] { cancel_tool(); });
  status_.draw(*session_, tool_, stroke_.brush().symmetry, stats_.last_work_ms(), kStatusHeight);
  draw_brush_cursor();
  draw_dialogs();
  TransferWindow::Events events = transfer_.draw(*session_, key_tapped());
  if (events.browse) files_.open(*events.browse);
  if (events.accepted) on_transfer_accepted(std::move(*events.accepted));
}

void App::draw_menu_bar() {
  if (!ImGui::BeginMainMenuBar()) return;
  draw_menu("File", ui::Menu::file);
  draw_menu("Edit", ui::Menu::edit);
  draw_menu("View", ui::Menu::view);
  draw_menu("Tools", ui::Menu::tools);
  draw_help_menu();
  ImGui::EndMainMenuBar();
}

// One menu, straight from the command table (plus Open Recent after Open).
void App::draw_menu(const char* title, ui::Menu menu) {
  if (!ImGui::BeginMenu(title)) return;
  for (const ui::Command* c : ui::menu_commands(menu)) {
    if (c->separator_before) ImGui::Separator();
    std::string label = c->label;
    if (c->id == ui::CommandId::undo) label += " " + session_->history().undo_label();
    if (c->id == ui::CommandId::redo) label += " " + session_->history().redo_label();
    const std::string keys = ui::shortcut_text(*c);
    const bool checked = commands_.checked(c->id).value_or(false);
    if (ImGui::MenuItem(label.c_str(), keys.empty() ? nullptr : keys.c_str(), checked, commands_.enabled(c->id)))
      commands_.run(c->id);
    command_tooltip(c->id);
    if (c->id == ui::CommandId::open_file && ImGui::BeginMenu("Open Recent", !recent_.paths().empty())) {
      for (const std::string& p : recent_.paths())
        if (ImGui::MenuItem(p.c_str())) request({ui::PendingAction::open_file, p});
      ImGui::EndMenu();
    }
  }
  ImGui::EndMenu();
}

void App::draw_help_menu() {
  if (!ImGui::BeginMenu("Help")) return;
  ImGui::TextUnformatted("Paint: LMB on the mesh (Ctrl subtracts, Shift smooths)");
  ImGui::TextUnformatted("Orbit: LMB on background or Alt+LMB");
  ImGui::TextUnformatted("Pan: MMB or Alt+MMB       Zoom: wheel (to cursor) or Alt+RMB");
  ImGui::Separator();
  for (const std::string& line : ui::help_lines()) ImGui::TextUnformatted(line.c_str());
  ImGui::Separator();
  ImGui::TextUnformatted("sculptkit - Sculpt Processing for Character Rigging");
  ImGui::EndMenu();
}

void App::draw_tools_window() {
  const ImGuiIO& io = ImGui::GetIO();
  const float top = ImGui::GetFrameHeight();
  ImGui::SetNextWindowPos(ImVec2(0, top));
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, io.DisplaySize.y - top - kStatusHeight));
  ImGui::Begin("Tools", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar);
  tool_panel_.draw(stroke_.brush(), commands_, tool_);
  sculpt_list_.draw(*session_, [this] { cancel_tool(); }, [this](const std::string& m) { show_error(m); },
                    [this](const std::string& m) { status(m); }, key_tapped());
  ImGui::End();
}

void App::draw_brush_cursor() {
  // Screenshots show the model, not wherever the pointer happens to rest.
  if (!stroke_.hover() || ImGui::GetIO().WantCaptureMouse || !options_.screenshot.empty()) return;
  const ImVec2 m = ImGui::GetIO().MousePos;
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  const ImU32 colour = ImGui::GetIO().KeyCtrl    ? IM_COL32(120, 170, 255, 220)
                       : ImGui::GetIO().KeyShift ? IM_COL32(200, 200, 200, 220)
                                                 : IM_COL32(255, 150, 60, 230);
  const float r = static_cast<float>(stroke_.brush().radius_px());
  draw->AddCircle(m, r, IM_COL32(0, 0, 0, 120), 64, 3.f);
  draw->AddCircle(m, r, colour, 64, 1.5f);
  draw->AddCircleFilled(m, 2.f, colour);
}

void App::draw_dialogs() {
  const KeyTapped tapped = key_tapped();
  dialogs_.draw_error(tapped);
  if (const auto outcome = dialogs_.draw_unsaved(tapped)) on_unsaved_answer(*outcome);
  if (const auto choice = dialogs_.draw_split(tapped)) on_split_answer(*choice);
  const Dialogs::RecoveryAnswer recovery = dialogs_.draw_recovery_offer(recovery_.path(), tapped);
  if (recovery.restore) perform({ui::PendingAction::restore_recovery, ""});
  if (recovery.discard) recovery_.remove();
  if (const auto choice = files_.draw(session_->document().path, tapped)) on_file_chosen(*choice);
}

}  // namespace sk::gui
