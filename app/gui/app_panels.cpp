// ImGui layout: menu bar, tool panel, sculpt list, status bar, brush cursor, dialogs.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <cstdio>
#include <filesystem>

#include "app/gui/app.h"

namespace sk::gui {

namespace {

void tooltip(const char* text) {
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

}  // namespace

void App::draw_ui() {
  draw_menu_bar();
  draw_tool_panel();
  draw_status_bar();
  draw_brush_cursor();
  draw_dialogs();
  if (transfer_open_) draw_transfer_dialog();
}

void App::draw_menu_bar() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) request({ui::PendingAction::open_file, ""});
    if (ImGui::BeginMenu("Open Recent", !recent_.paths().empty())) {
      for (const std::string& p : recent_.paths())
        if (ImGui::MenuItem(p.c_str())) request({ui::PendingAction::open_file, p});
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Save", "Ctrl+S")) save();
    if (ImGui::MenuItem("Export glTF morph targets...", "Ctrl+E")) {
      browse_for_ = BrowseFor::save_as;
      browser_popup_pending_ = true;
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Sculpt Transfer...", "Ctrl+T")) open_transfer_dialog();
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) request({ui::PendingAction::quit, ""});
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    const std::string undo_text = "Undo " + session_->history().undo_label();
    const std::string redo_text = "Redo " + session_->history().redo_label();
    if (ImGui::MenuItem(undo_text.c_str(), "Ctrl+Z", false, session_->history().can_undo())) undo();
    if (ImGui::MenuItem(redo_text.c_str(), "Ctrl+Shift+Z", false, session_->history().can_redo())) redo();
    ImGui::Separator();
    if (ImGui::MenuItem("Select all", "Ctrl+A")) select_all(true);
    if (ImGui::MenuItem("Clear selection", "Ctrl+D")) select_all(false);
    if (ImGui::MenuItem("Invert selection", "Ctrl+I")) invert();
    if (ImGui::MenuItem("Grow selection", "G")) grow(true);
    if (ImGui::MenuItem("Shrink selection", "Shift+G")) grow(false);
    if (ImGui::MenuItem("Select connected part", "L (under cursor)")) select_connected_under_cursor();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Frame selection / mesh", "F")) frame_view();
    if (ImGui::MenuItem("Front", "1 / Num1")) camera_.set_preset(ui::ViewPreset::front);
    if (ImGui::MenuItem("Side", "3 / Num3")) camera_.set_preset(ui::ViewPreset::right);
    if (ImGui::MenuItem("Top", "7 / Num7")) camera_.set_preset(ui::ViewPreset::top);
    ImGui::Separator();
    ImGui::MenuItem("Wireframe (polygon edges)", "W", &draw_.wireframe);
    ImGui::MenuItem("Flat shading", nullptr, &draw_.flat_shading);
    ImGui::MenuItem("Selection overlay", nullptr, &draw_.show_selection);
    ImGui::MenuItem("Displacement heat map", "H", &heat_map_);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Tools")) {
    if (ImGui::MenuItem("Bandage", "B")) start_tool(ui::ToolKind::bandage);
    if (ImGui::MenuItem("Relax", "R")) start_tool(ui::ToolKind::relax);
    if (ImGui::MenuItem("Apply", "Enter", false, tool_.kind() != ui::ToolKind::none)) apply_tool();
    if (ImGui::MenuItem("Cancel", "Esc", false, tool_.kind() != ui::ToolKind::none)) cancel_tool();
    ImGui::Separator();
    ImGui::MenuItem("Live mode", nullptr, &settings_.live);
    ImGui::MenuItem("X symmetry", "X", &symmetry_);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    ImGui::TextUnformatted("Paint: LMB on the mesh (Ctrl subtracts, Shift smooths)");
    ImGui::TextUnformatted("Brush radius: [ and ]      Symmetry: X");
    ImGui::TextUnformatted("Orbit: LMB on background or Alt+LMB");
    ImGui::TextUnformatted("Pan: MMB or Alt+MMB       Zoom: wheel (to cursor) or Alt+RMB");
    ImGui::TextUnformatted("Bandage: B   Relax: R   Apply: Enter   Cancel: Esc");
    ImGui::Separator();
    ImGui::TextUnformatted("sculptkit - Sculpt Processing for Character Rigging");
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void App::draw_tool_panel() {
  const ImGuiIO& io = ImGui::GetIO();
  const float top = ImGui::GetFrameHeight();
  ImGui::SetNextWindowPos(ImVec2(0, top));
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, io.DisplaySize.y - top - kStatusHeight));
  ImGui::Begin("Tools", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar);

  if (ImGui::CollapsingHeader("Selection brush", ImGuiTreeNodeFlags_DefaultOpen)) {
    float radius = static_cast<float>(brush_radius_px_);
    if (ImGui::SliderFloat("Radius px", &radius, 3.f, 600.f, "%.0f", ImGuiSliderFlags_Logarithmic))
      brush_radius_px_ = radius;
    tooltip("Brush radius on screen ([ and ])");
    float strength = static_cast<float>(brush_strength_);
    if (ImGui::SliderFloat("Strength", &strength, 0.01f, 1.f)) brush_strength_ = strength;
    int falloff = static_cast<int>(brush_falloff_);
    if (ImGui::Combo("Falloff", &falloff, "smooth\0linear\0constant\0"))
      brush_falloff_ = static_cast<Falloff>(falloff);
    ImGui::Checkbox("Symmetry", &symmetry_);
    tooltip("Mirror every dab across the plane (X); vertices matched by mirrored rest position");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    ImGui::Combo("##axis", &symmetry_axis_, "X plane\0Y plane\0Z plane\0");
    if (ImGui::Button("Grow")) grow(true);
    tooltip("G");
    ImGui::SameLine();
    if (ImGui::Button("Shrink")) grow(false);
    tooltip("Shift+G");
    ImGui::SameLine();
    if (ImGui::Button("Invert")) invert();
    tooltip("Ctrl+I");
    ImGui::SameLine();
    if (ImGui::Button("Clear")) select_all(false);
    tooltip("Ctrl+D");
    ImGui::TextDisabled("Ctrl subtracts, Shift smooths");
  }

  const bool live_tool = tool_.kind() != ui::ToolKind::none;
  auto tool_buttons = [&](ui::ToolKind kind, const char* key) {
    const bool active = tool_.kind() == kind;
    const std::string run_label = std::string(active ? "Re-solve" : "Start") + "##" + ui::tool_name(kind);
    if (ImGui::Button(run_label.c_str())) start_tool(kind);
    tooltip(key);
    ImGui::SameLine();
    ImGui::BeginDisabled(!active || !tool_.preview());
    if (ImGui::Button((std::string("Apply##") + ui::tool_name(kind)).c_str())) apply_tool();
    ImGui::EndDisabled();
    tooltip("Enter: commit into the active sculpt");
    ImGui::SameLine();
    ImGui::BeginDisabled(!active);
    if (ImGui::Button((std::string("Cancel##") + ui::tool_name(kind)).c_str())) cancel_tool();
    ImGui::EndDisabled();
    tooltip("Esc");
    if (active) {
      ImGui::SameLine();
      ImGui::TextColored(ImVec4(1, 0.6f, 0.2f, 1), tool_.busy() ? "solving" : "live");
    }
  };
  if (ImGui::CollapsingHeader("Bandage  (B)", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::SliderInt("Continuity", &settings_.bandage.power, 1, 3,
                     settings_.bandage.power == 1 ? "C0 membrane" : settings_.bandage.power == 2 ? "C1 thin plate" : "C2");
    tooltip("Power of the Laplacian: 2 (thin plate) is smooth across the selection border");
    int lap = static_cast<int>(settings_.bandage.laplacian);
    if (ImGui::Combo("Laplacian", &lap, "polygon (cotan on triangles)\0uniform\0"))
      settings_.bandage.laplacian = static_cast<LaplacianKind>(lap);
    ImGui::Checkbox("Keep volume", &settings_.bandage.keep_volume);
    tooltip("Inflate the fill smoothly so the part gets its rest volume back");
    tool_buttons(ui::ToolKind::bandage, "B: fill the painted region with the smooth surface");
  }
  if (ImGui::CollapsingHeader("Relax  (R)", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::SliderInt("Iterations", &settings_.relax.iterations, 1, 200);
    float step = static_cast<float>(settings_.relax.step);
    if (ImGui::SliderFloat("Step", &step, 0.05f, 1.f)) settings_.relax.step = step;
    float alpha = static_cast<float>(settings_.relax.alpha);
    if (ImGui::SliderFloat("Rest influence", &alpha, 0.f, 1.f)) settings_.relax.alpha = alpha;
    tooltip("1 restores the rest detail (rotated), 0 is span-aware smoothing");
    float volume = static_cast<float>(settings_.relax.volume);
    if (ImGui::SliderFloat("Volume", &volume, 0.f, 1.f)) settings_.relax.volume = volume;
    ImGui::Checkbox("Pin selection border", &settings_.relax.pin_border);
    bool implicit = settings_.relax.solver == RelaxSolver::implicit_local_global;
    if (ImGui::Checkbox("Implicit solve", &implicit))
      settings_.relax.solver = implicit ? RelaxSolver::implicit_local_global : RelaxSolver::explicit_sweeps;
    tooltip("Reaches the fixed point at once (slid edge loops); costs a factorization per region");
    tool_buttons(ui::ToolKind::relax, "R: relax the painted region towards the rest detail");
  }
  ImGui::Checkbox("Live mode", &settings_.live);
  tooltip("Re-solve after every dab in a worker thread; the viewport shows the newest result");
  if (live_tool && !tool_.last_note().empty()) ImGui::TextDisabled("%s", tool_.last_note().c_str());

  draw_sculpt_list();
  ImGui::End();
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
  if (ImGui::Button("New sculpt from rest")) {
    session_->add_sculpt({session_->unique_name("sculpt"), doc.rest}, "New sculpt");
  }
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
  ImGui::Text("%d verts  %d faces (%d quads)  %zu sculpts%s | %s | %s%s | solve %.1f ms | frame %.1f ms | %s",
              t.num_vertices(), t.num_faces(), num_quads_, session_->document().sculpts.size(),
              session_->modified() ? " *" : "", shape.c_str(), ui::tool_name(tool_.kind()),
              symmetry_ ? " +X sym" : "", tool_.last_solve_ms(), frame_work_ms_, status_.c_str());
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
  const float r = static_cast<float>(brush_radius_px_);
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
  draw_file_browser();
}

void App::draw_export_options() {
  ImGui::Checkbox("Normal deltas", &export_options_.normal_deltas);
  tooltip("Also write NORMAL morph deltas (some importers recompute normals anyway)");
  ImGui::SameLine();
  ImGui::Checkbox("Sparse accessors", &export_options_.sparse);
  tooltip("Smaller files for local sculpts; some importers do not support sparse morph targets");
  ImGui::SameLine();
  if (ImGui::RadioButton(".glb", export_glb_)) export_glb_ = true;
  ImGui::SameLine();
  if (ImGui::RadioButton(".gltf", !export_glb_)) export_glb_ = false;
  // Keep the typed name's extension in step with the format choice.
  std::filesystem::path name(browser_.file_name);
  const std::string ext = export_glb_ ? ".glb" : ".gltf";
  if (!browser_.file_name.empty() && name.extension() != ext &&
      (name.extension() == ".glb" || name.extension() == ".gltf" || name.extension().empty()))
    browser_.file_name = name.replace_extension(ext).string();
}

void App::draw_file_browser() {
  if (browser_popup_pending_) {
    browser_popup_pending_ = false;
    browser_error_.clear();
    const std::string& doc_path = session_->document().path;
    if (!doc_path.empty()) browser_.open(doc_path);
    if (browse_for_ == BrowseFor::save_as) {
      std::filesystem::path p(doc_path.empty() ? "sculpts.glb" : doc_path);
      browser_.file_name = p.filename().replace_extension(export_glb_ ? ".glb" : ".gltf").string();
    } else if (browse_for_ == BrowseFor::open) {
      browser_.file_name.clear();
    }
    browser_.refresh();
    ImGui::OpenPopup("File");
  }
  ImGui::SetNextWindowSize(ImVec2(640, 460), ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal("File", nullptr)) return;
  const char* title = browse_for_ == BrowseFor::open               ? "Open glTF / GLB / OBJ"
                      : browse_for_ == BrowseFor::save_as          ? "Export glTF morph targets"
                      : browse_for_ == BrowseFor::transfer_source  ? "Transfer source"
                      : browse_for_ == BrowseFor::transfer_target  ? "Transfer target"
                                                                   : "Sculpt OBJ";
  ImGui::TextUnformatted(title);
  if (ImGui::Button("Up")) browser_error_ = browser_.up();
  ImGui::SameLine();
  ImGui::TextUnformatted(browser_.folder().c_str());
  bool double_clicked_file = false;
  ImGui::BeginChild("entries", ImVec2(0, -ImGui::GetFrameHeightWithSpacing() * 3), true);
  for (const ui::BrowserEntry& e : browser_.entries()) {
    const std::string label = (e.is_directory ? "[dir] " : "      ") + e.name;
    if (ImGui::Selectable(label.c_str(), !e.is_directory && e.name == browser_.file_name,
                          ImGuiSelectableFlags_AllowDoubleClick)) {
      const ui::BrowserEntry copy = e;  // activate() may rebuild entries()
      browser_error_ = browser_.activate(copy);
      double_clicked_file = !copy.is_directory && ImGui::IsMouseDoubleClicked(0);
      break;
    }
  }
  ImGui::EndChild();
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  const bool enter = ImGui::InputText("File", &browser_.file_name, ImGuiInputTextFlags_EnterReturnsTrue) ||
                     key_tapped(GLFW_KEY_ENTER) || key_tapped(GLFW_KEY_KP_ENTER);
  if (browse_for_ == BrowseFor::save_as) draw_export_options();
  if (!browser_error_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", browser_error_.c_str());
  const bool ok = ImGui::Button(browse_for_ == BrowseFor::save_as ? "Export" : "Open") || enter ||
                  double_clicked_file;
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel") || key_tapped(GLFW_KEY_ESCAPE);
  if (ok) {
    const std::string path = browser_.chosen_path();
    if (path.empty()) {
      browser_error_ = "type or pick a file name";
    } else if (std::filesystem::is_directory(path)) {
      browser_error_ = browser_.open(path);
      browser_.file_name.clear();
    } else {
      ImGui::CloseCurrentPopup();
      switch (browse_for_) {
        case BrowseFor::open: open_file(path); break;
        case BrowseFor::save_as: save_to(path, path == session_->document().path); break;
        case BrowseFor::transfer_source: if (transfer_) transfer_->source_path = path; break;
        case BrowseFor::transfer_target: if (transfer_) transfer_->target_path = path; break;
        case BrowseFor::transfer_sculpt_obj: if (transfer_) transfer_->source_sculpt_objs.push_back(path); break;
        case BrowseFor::none: break;
      }
      browse_for_ = BrowseFor::none;
    }
  } else if (cancel) {
    ImGui::CloseCurrentPopup();
    browse_for_ = BrowseFor::none;
  }
  ImGui::EndPopup();
}

}  // namespace sk::gui
