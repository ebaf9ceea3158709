// ImGui layout: menu bar, tool panel, sculpt list, status bar, brush cursor, dialogs.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "app/gui/app.h"
#include "core/mesh/brush_settings.h"

namespace sk::gui {

namespace {

void tooltip(const char* text) {
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

// A command's help text and shortcut, for the widget just drawn.
void command_tooltip(ui::CommandId id) {
  if (!ImGui::IsItemHovered()) return;
  const ui::Command& c = ui::command(id);
  const std::string keys = ui::shortcut_text(c);
  if (keys.empty()) ImGui::SetTooltip("%s", c.help);
  else ImGui::SetTooltip("%s (%s)", c.help, keys.c_str());
}

// A slider over the setting's soft range (core's settings table). A Ctrl+click typed value is
// kept up to the table's limits: ImGui does not clamp typed values without AlwaysClamp.
float accepted(const Setting& s, float value) {
  const double low = s.min_exclusive ? s.soft_min : s.min;
  return static_cast<float>(std::clamp(static_cast<double>(value), low, s.max));
}

bool setting_slider(const char* label, const Setting& s, int& value, const char* format = "%d") {
  if (!ImGui::SliderInt(label, &value, static_cast<int>(s.soft_min), static_cast<int>(s.soft_max),
                        format))
    return false;
  value = static_cast<int>(accepted(s, static_cast<float>(value)));
  return true;
}

bool setting_slider(const char* label, const Setting& s, double& value, const char* format = "%.3f",
                    ImGuiSliderFlags flags = ImGuiSliderFlags_None) {
  float shown = static_cast<float>(value);
  if (!ImGui::SliderFloat(label, &shown, static_cast<float>(s.soft_min),
                          static_cast<float>(s.soft_max), format, flags))
    return false;
  value = accepted(s, shown);
  return true;
}

// A combo over a choice setting's names.
bool setting_combo(const char* label, const Setting& s, int& index) {
  auto name = [](void* data, int i, const char** text) {
    *text = static_cast<const Setting*>(data)->name_of(i);
    return true;
  };
  return ImGui::Combo(label, &index, name, const_cast<Setting*>(&s), s.choice_count);
}

}  // namespace

void App::draw_ui() {
  draw_menu_bar();
  draw_tool_panel();
  draw_parts_panel();
  pose_.draw(*session_, ImGui::GetIO().DisplaySize.x, ImGui::GetFrameHeight(), tool_.kind() != ui::ToolKind::none,
             [this] { cancel_tool(); });
  draw_status_bar();
  draw_brush_cursor();
  draw_dialogs();
  TransferWindow::Events events = transfer_.draw(*session_, [this](int key) { return key_tapped(key); });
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

void App::draw_tool_panel() {
  const ImGuiIO& io = ImGui::GetIO();
  const float top = ImGui::GetFrameHeight();
  ImGui::SetNextWindowPos(ImVec2(0, top));
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, io.DisplaySize.y - top - kStatusHeight));
  ImGui::Begin("Tools", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar);

  draw_brush_section();

  const bool live_tool = tool_.kind() != ui::ToolKind::none;
  if (ImGui::CollapsingHeader("Bandage  (B)", ImGuiTreeNodeFlags_DefaultOpen)) {
    setting_slider("Continuity", bandage_settings::power, settings_.bandage.power,
                   settings_.bandage.power == 1 ? "C0 membrane" : settings_.bandage.power == 2 ? "C1 thin plate" : "C2");
    tooltip("Power of the Laplacian: 2 (thin plate) is smooth across the selection border");
    int lap = static_cast<int>(settings_.bandage.laplacian);
    if (ImGui::Combo("Laplacian", &lap, "polygon (cotan on triangles)\0uniform\0"))
      settings_.bandage.laplacian = static_cast<LaplacianKind>(lap);
    ImGui::Checkbox("Keep volume", &settings_.bandage.keep_volume);
    tooltip("Inflate the fill smoothly so the part gets its rest volume back");
    draw_tool_section(ui::ToolKind::bandage);
  }
  if (ImGui::CollapsingHeader("Relax  (R)", ImGuiTreeNodeFlags_DefaultOpen)) {
    setting_slider("Iterations", relax_settings::iterations, settings_.relax.iterations);
    setting_slider("Step", relax_settings::step, settings_.relax.step);
    setting_slider("Rest influence", relax_settings::alpha, settings_.relax.alpha);
    tooltip("1 restores the rest detail (rotated), 0 is span-aware smoothing");
    setting_slider("Volume", relax_settings::volume, settings_.relax.volume);
    ImGui::Checkbox("Pin selection border", &settings_.relax.pin_border);
    bool implicit = settings_.relax.solver == RelaxSolver::implicit_local_global;
    if (ImGui::Checkbox("Implicit solve", &implicit))
      settings_.relax.solver = implicit ? RelaxSolver::implicit_local_global : RelaxSolver::explicit_sweeps;
    tooltip("Reaches the fixed point at once (slid edge loops); costs a factorization per region");
    draw_tool_section(ui::ToolKind::relax);
  }
  ImGui::Checkbox("Live mode", &settings_.live);
  command_tooltip(ui::CommandId::live_mode);
  if (live_tool && !tool_.last_note().empty()) ImGui::TextDisabled("%s", tool_.last_note().c_str());

  draw_sculpt_list();
  ImGui::End();
}

// The outliner: every part with its mesh, vertex count and the sculpts its mesh carries; the
// picked row is what Hide / Isolate / Lock act on. Parts without the active sculpt are greyed.
// Its own window in the viewport's bottom-right corner, so it is in view without scrolling.
void App::draw_parts_panel() {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - 10, io.DisplaySize.y - kStatusHeight - 10), ImGuiCond_Always,
                          ImVec2(1, 1));
  ImGui::SetNextWindowSize(ImVec2(340, 0));
  ImGui::Begin("Parts", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings);
  draw_parts_rows();
  ImGui::End();
}

void App::draw_parts_rows() {
  const std::vector<Part>& parts = session_->parts();
  const ui::PartsState& state = session_->parts_state();
  const int active = session_->active_sculpt();
  const std::string sculpt = active < 0 ? "" : session_->document().sculpts[static_cast<size_t>(active)].name;
  const PartMask greyed = ui::greyed_parts(parts, sculpt);
  if (!sculpt.empty()) ImGui::TextWrapped("'%s' is on: %s", sculpt.c_str(), ui::parts_carrying_text(parts, sculpt).c_str());
  ImGui::BeginChild("parts_list", ImVec2(0, 110), true);
  for (int p = 0; p < static_cast<int>(parts.size()); ++p) {
    const Part& part = parts[static_cast<size_t>(p)];
    std::string sculpts;
    for (const std::string& s : part.sculpts) sculpts += (sculpts.empty() ? "" : ", ") + s;
    const std::string row = std::string(state.hidden[p] ? "[hidden] " : "") + (state.locked[p] ? "[locked] " : "") +
                            part.node + "  (" + part.mesh + ", " + std::to_string(part.vertex_count) + " v)" +
                            (sculpts.empty() ? "" : "  " + sculpts) + "##part" + std::to_string(p);
    if (greyed[p]) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    if (ImGui::Selectable(row.c_str(), picked_part_ == p)) picked_part_ = p;
    if (greyed[p]) ImGui::PopStyleColor();
  }
  ImGui::EndChild();
  auto button = [this](const char* label, ui::CommandId id, bool same_line) {
    if (same_line) ImGui::SameLine();
    if (ImGui::Button(label)) commands_.run(id);
    command_tooltip(id);
  };
  button("Hide", ui::CommandId::hide_part, false);
  button("Isolate", ui::CommandId::isolate_part, true);
  button("Lock", ui::CommandId::lock_part, true);
  button("Show all", ui::CommandId::show_all_parts, true);
}

void App::draw_brush_section() {
  if (!ImGui::CollapsingHeader("Selection brush", ImGuiTreeNodeFlags_DefaultOpen)) return;
  double radius = brush_.radius_px();
  if (setting_slider("Radius px", brush_settings::radius_px, radius, "%.0f",
                     ImGuiSliderFlags_Logarithmic))
    brush_.set_radius_px(radius);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Brush radius on screen (%s and %s)",
                      ui::shortcut_text(ui::command(ui::CommandId::brush_smaller)).c_str(),
                      ui::shortcut_text(ui::command(ui::CommandId::brush_larger)).c_str());
  setting_slider("Strength", brush_settings::strength, brush_.strength);
  int falloff = static_cast<int>(brush_.falloff);
  if (setting_combo("Falloff", brush_settings::falloff, falloff)) brush_.falloff = static_cast<Falloff>(falloff);
  ImGui::Checkbox("Symmetry", &brush_.symmetry);
  command_tooltip(ui::CommandId::symmetry);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  ImGui::Combo("##axis", &brush_.symmetry_axis, "X plane\0Y plane\0Z plane\0");
  auto button = [this](const char* label, ui::CommandId id, bool same_line) {
    if (same_line) ImGui::SameLine();
    if (ImGui::Button(label)) commands_.run(id);
    command_tooltip(id);
  };
  button("Grow", ui::CommandId::grow_selection, false);
  button("Shrink", ui::CommandId::shrink_selection, true);
  button("Invert", ui::CommandId::invert_selection, true);
  button("Clear", ui::CommandId::clear_selection, true);
  ImGui::TextDisabled("Ctrl subtracts, Shift smooths");
}

// Start / Re-solve, Apply and Cancel of one tool, with its state.
void App::draw_tool_section(ui::ToolKind kind) {
  const bool active = tool_.kind() == kind;
  const char* name = ui::tool_name(kind);
  const std::string run_label = std::string(active ? "Re-solve" : "Start") + "##" + name;
  if (ImGui::Button(run_label.c_str())) start_tool(kind);
  command_tooltip(kind == ui::ToolKind::bandage ? ui::CommandId::bandage : ui::CommandId::relax);
  ImGui::SameLine();
  ImGui::BeginDisabled(!active || !tool_.preview());
  if (ImGui::Button((std::string("Apply##") + name).c_str())) apply_tool();
  ImGui::EndDisabled();
  command_tooltip(ui::CommandId::apply_tool);
  ImGui::SameLine();
  ImGui::BeginDisabled(!active);
  if (ImGui::Button((std::string("Cancel##") + name).c_str())) cancel_tool();
  ImGui::EndDisabled();
  command_tooltip(ui::CommandId::cancel_tool);
  if (active) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1, 0.6f, 0.2f, 1), tool_.busy() ? "solving" : "live");
  }
}

void App::draw_sculpt_list() {
  if (!ImGui::CollapsingHeader("Sculpts", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const Document& doc = session_->document();
  const int active = session_->active_sculpt();
  ImGui::BeginChild("sculpt_list", ImVec2(0, 160), true);
  if (ImGui::Selectable("(rest)", active == -1)) {
    cancel_tool();
    session_->set_active_sculpt(-1);
  }
  for (int i = 0; i < static_cast<int>(doc.sculpts.size()); ++i) {
    ImGui::PushID(i);
    if (ImGui::Selectable(doc.sculpts[i].name.c_str(), active == i)) {
      cancel_tool();
      session_->set_active_sculpt(i);
    }
    ImGui::PopID();
  }
  ImGui::EndChild();
  float weight = static_cast<float>(session_->preview_weight());
  ImGui::BeginDisabled(active < 0);
  if (ImGui::SliderFloat("Weight", &weight, 0.f, 1.f)) session_->set_preview_weight(weight);
  tooltip("Preview the active sculpt at partial strength (tools always use full strength)");
  static std::string rename_buffer;
  if (ImGui::Button("Rename")) {
    rename_buffer = doc.sculpts[static_cast<std::size_t>(std::max(active, 0))].name;
    ImGui::OpenPopup("Rename sculpt");
  }
  ImGui::SameLine();
  if (ImGui::Button("Copy")) {
    if (auto m = session_->copy_sculpt(active); !m.empty()) show_error(m);
  }
  ImGui::SameLine();
  if (ImGui::Button("Delete")) {
    cancel_tool();
    if (auto m = session_->delete_sculpt(active); !m.empty()) show_error(m);
  }
  ImGui::SameLine();
  if (ImGui::Button("Reset")) {
    if (auto m = session_->reset_sculpt_to_rest(active); !m.empty()) show_error(m);
  }
  tooltip("Reset the active sculpt to the rest shape");
  ImGui::EndDisabled();
  static PartMask new_sculpt_scope;
  if (ImGui::Button("New sculpt from rest")) {
    new_sculpt_scope = ui::new_sculpt_parts(session_->parts(), session_->selection());
    ImGui::OpenPopup("New sculpt from rest");
  }
  tooltip("A copy of the rest on the parts you choose (default: the parts under the selection)");
  symmetry_.draw(*session_, [this] { cancel_tool(); },
                 [this](const std::string& message) { show_error(message); },
                 [this](const std::string& message) { status(message); });
  draw_new_sculpt_popup(new_sculpt_scope);
  if (ImGui::BeginPopupModal("Rename sculpt", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const bool enter = ImGui::InputText("Name", &rename_buffer, ImGuiInputTextFlags_EnterReturnsTrue) ||
                       key_tapped(GLFW_KEY_ENTER);
    if (enter || ImGui::Button("OK")) {
      if (auto m = session_->rename_sculpt(session_->active_sculpt(), rename_buffer); !m.empty()) show_error(m);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

// Which parts a new sculpt from the rest covers; ticking one instance ticks its whole mesh.
void App::draw_new_sculpt_popup(PartMask& scope) {
  if (!ImGui::BeginPopupModal("New sculpt from rest", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::TextUnformatted("The new sculpt covers these parts; the tools change only them:");
  const std::vector<Part>& parts = session_->parts();
  for (size_t p = 0; p < parts.size() && p < scope.size(); ++p) {
    bool on = scope[p];
    const std::string label = parts[p].node + "  (" + parts[p].mesh + ")##new" + std::to_string(p);
    if (ImGui::Checkbox(label.c_str(), &on))
      for (size_t q = 0; q < parts.size(); ++q)
        if (parts[q].mesh == parts[p].mesh) scope[q] = on;
  }
  if (ImGui::Button("Create") || key_tapped(GLFW_KEY_ENTER)) {
    cancel_tool();
    if (auto m = session_->add_sculpt_from_rest(scope); !m.empty()) show_error(m);
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || key_tapped(GLFW_KEY_ESCAPE)) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

void App::draw_status_bar() {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, io.DisplaySize.y - kStatusHeight));
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, kStatusHeight));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 4));
  ImGui::Begin("Status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
  const Topology& t = *session_->document().topology;
  const int active = session_->active_sculpt();
  const std::string shape = active < 0 ? "rest" : session_->document().sculpts[active].name;
  const std::string solve = tool_.status().text();
  ImGui::Text("%d verts  %d faces (%d quads)  %zu sculpts%s | %s | %s%s | %s%sframe %.1f ms | %s",
              t.num_vertices(), t.num_faces(), num_quads_, session_->document().sculpts.size(),
              session_->modified() ? " *" : "", shape.c_str(), ui::tool_name(tool_.kind()),
              brush_.symmetry ? " +X sym" : "", solve.c_str(), solve.empty() ? "" : " | ",
              frame_work_ms_, status_.c_str());
  ImGui::End();
  ImGui::PopStyleVar();
}

void App::draw_brush_cursor() {
  // Screenshots show the model, not wherever the pointer happens to rest.
  if (!hover_hit_ || ImGui::GetIO().WantCaptureMouse || !options_.screenshot.empty()) return;
  const ImVec2 m = ImGui::GetIO().MousePos;
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  const ImU32 colour = ImGui::GetIO().KeyCtrl    ? IM_COL32(120, 170, 255, 220)
                       : ImGui::GetIO().KeyShift ? IM_COL32(200, 200, 200, 220)
                                                 : IM_COL32(255, 150, 60, 230);
  const float r = static_cast<float>(brush_.radius_px());
  draw->AddCircle(m, r, IM_COL32(0, 0, 0, 120), 64, 3.f);
  draw->AddCircle(m, r, colour, 64, 1.5f);
  draw->AddCircleFilled(m, 2.f, colour);
}

void App::draw_dialogs() {
  if (error_popup_pending_) {
    ImGui::OpenPopup("Error");
    error_popup_pending_ = false;
  }
  if (ImGui::BeginPopupModal("Error", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::PushTextWrapPos(560);
    ImGui::TextUnformatted(error_message_.c_str());
    ImGui::PopTextWrapPos();
    if (ImGui::Button("OK") || key_tapped(GLFW_KEY_ENTER) || key_tapped(GLFW_KEY_ESCAPE))
      ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }

  draw_unsaved_prompt();
  draw_split_prompt();
  draw_recovery_offer();
  if (const auto choice = files_.draw(session_->document().path, [this](int key) { return key_tapped(key); }))
    on_file_chosen(*choice);
}

void App::draw_unsaved_prompt() {
  if (prompt_popup_pending_) {
    ImGui::OpenPopup("Unsaved changes");
    prompt_popup_pending_ = false;
  }
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("The document has unsaved changes. Save them first?");
    std::optional<ui::PromptChoice> choice;
    if (ImGui::Button("Save")) choice = ui::PromptChoice::save;
    ImGui::SameLine();
    if (ImGui::Button("Discard")) choice = ui::PromptChoice::discard;
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || key_tapped(GLFW_KEY_ESCAPE)) choice = ui::PromptChoice::cancel;
    if (choice) {
      ImGui::CloseCurrentPopup();
      ui::PromptOutcome out = unsaved_.resolve(*choice);
      if (out.action) {
        const Document& doc = session_->document();
        const bool in_place = can_save_in_place();
        if (!out.save_first) perform(*out.action);
        else if (in_place && save_to(doc.path, true)) perform(*out.action);
        else if (!in_place) save();  // Save As; the user repeats the action afterwards
      }
      if (!out.action) accepted_transfer_.reset();
    }
    ImGui::EndPopup();
  }
}

void App::draw_split_prompt() {
  if (split_popup_pending_) {
    ImGui::OpenPopup("Split instances?");
    split_popup_pending_ = false;
  }
  if (!ImGui::BeginPopupModal("Split instances?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  if (split_.pending()) {
    ImGui::PushTextWrapPos(560);  // as the Error modal: an auto-sized window wraps at its own width
    ImGui::TextUnformatted(split_.pending()->question.c_str());
    ImGui::PopTextWrapPos();
  }
  std::optional<ui::SplitChoice> choice;
  if (ImGui::Button("Split instances")) choice = ui::SplitChoice::split;
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || key_tapped(GLFW_KEY_ESCAPE)) choice = ui::SplitChoice::cancel;
  if (choice) {
    ImGui::CloseCurrentPopup();
    const std::string path = split_.pending() ? split_.pending()->path : "";
    try {
      if (auto warnings = split_.resolve(*choice, session_->document())) saved(path, *warnings);
      else status("not saved: the instances stay shared, the edit is kept");
    } catch (const std::exception& e) {
      show_error(e.what());
    }
  }
  ImGui::EndPopup();
}

void App::draw_recovery_offer() {
  if (offer_recovery_) {
    ImGui::OpenPopup("Restore unsaved work?");
    offer_recovery_ = false;
  }
  if (ImGui::BeginPopupModal("Restore unsaved work?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("sculptkit did not close cleanly. A recovery copy exists:\n%s", recovery_path_.c_str());
    // Enter restores, Esc discards (the keyboard path a person expects, and what the GUI test drives).
    if (ImGui::Button("Restore (Enter)") || key_tapped(GLFW_KEY_ENTER) || key_tapped(GLFW_KEY_KP_ENTER)) {
      ImGui::CloseCurrentPopup();
      perform({ui::PendingAction::restore_recovery, ""});
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard (Esc)") || key_tapped(GLFW_KEY_ESCAPE)) {
      ImGui::CloseCurrentPopup();
      std::error_code ec;
      std::filesystem::remove(recovery_path_, ec);
    }
    ImGui::EndPopup();
  }
}

}  // namespace sk::gui
