#include "app/gui/sculpt_list_panel.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>

#include "app/gui/widgets.h"
#include "app/ui/parts_state.h"

namespace sk::gui {

void SculptListPanel::draw(ui::DocumentSession& session, const std::function<void()>& before_edit,
                           const std::function<void(const std::string&)>& report,
                           const std::function<void(const std::string&)>& done, const KeyTapped& tapped) {
  if (!ImGui::CollapsingHeader("Sculpts", ImGuiTreeNodeFlags_DefaultOpen)) return;
  draw_list(session, before_edit);
  draw_edit_buttons(session, before_edit, report);
  if (ImGui::Button("New sculpt from rest")) {
    new_sculpt_scope_ = ui::new_sculpt_parts(session.parts(), session.selection());
    ImGui::OpenPopup("New sculpt from rest");
  }
  tooltip("A copy of the rest on the parts you choose (default: the parts under the selection)");
  symmetry_.draw(session, before_edit, report, done);
  draw_new_sculpt_popup(session, before_edit, report, tapped);
  draw_rename_popup(session, report, tapped);
}

void SculptListPanel::draw_list(ui::DocumentSession& session, const std::function<void()>& before_edit) {
  const Document& doc = session.document();
  const int active = session.active_sculpt();
  ImGui::BeginChild("sculpt_list", ImVec2(0, 160), true);
  if (ImGui::Selectable("(rest)", active == -1)) {
    before_edit();
    session.set_active_sculpt(-1);
  }
  for (int i = 0; i < static_cast<int>(doc.sculpts.size()); ++i) {
    ImGui::PushID(i);
    if (ImGui::Selectable(doc.sculpts[i].name.c_str(), active == i)) {
      before_edit();
      session.set_active_sculpt(i);
    }
    ImGui::PopID();
  }
  ImGui::EndChild();
}

// The weight slider and the edits of the active sculpt (disabled on the rest).
void SculptListPanel::draw_edit_buttons(ui::DocumentSession& session, const std::function<void()>& before_edit,
                                        const std::function<void(const std::string&)>& report) {
  const int active = session.active_sculpt();
  float weight = static_cast<float>(session.preview_weight());
  ImGui::BeginDisabled(active < 0);
  if (ImGui::SliderFloat("Weight", &weight, 0.f, 1.f)) session.set_preview_weight(weight);
  tooltip("Preview the active sculpt at partial strength (tools always use full strength)");
  if (ImGui::Button("Rename")) {
    rename_buffer_ = session.document().sculpts[static_cast<std::size_t>(std::max(active, 0))].name;
    ImGui::OpenPopup("Rename sculpt");
  }
  ImGui::SameLine();
  if (ImGui::Button("Copy")) {
    if (auto m = session.copy_sculpt(active); !m.empty()) report(m);
  }
  ImGui::SameLine();
  if (ImGui::Button("Delete")) {
    before_edit();
    if (auto m = session.delete_sculpt(active); !m.empty()) report(m);
  }
  ImGui::SameLine();
  if (ImGui::Button("Reset")) {
    if (auto m = session.reset_sculpt_to_rest(active); !m.empty()) report(m);
  }
  tooltip("Reset the active sculpt to the rest shape");
  ImGui::EndDisabled();
}

void SculptListPanel::draw_rename_popup(ui::DocumentSession& session,
                                        const std::function<void(const std::string&)>& report,
                                        const KeyTapped& tapped) {
  if (!ImGui::BeginPopupModal("Rename sculpt", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  const bool enter = ImGui::InputText("Name", &rename_buffer_, ImGuiInputTextFlags_EnterReturnsTrue) ||
                     tapped(GLFW_KEY_ENTER);
  if (enter || ImGui::Button("OK")) {
    if (auto m = session.rename_sculpt(session.active_sculpt(), rename_buffer_); !m.empty()) report(m);
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

void SculptListPanel::draw_new_sculpt_popup(ui::DocumentSession& session, const std::function<void()>& before_edit,
                                            const std::function<void(const std::string&)>& report,
                                            const KeyTapped& tapped) {
  if (!ImGui::BeginPopupModal("New sculpt from rest", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::TextUnformatted("The new sculpt covers these parts; the tools change only them:");
  const std::vector<Part>& parts = session.parts();
  PartMask& scope = new_sculpt_scope_;
  for (size_t p = 0; p < parts.size() && p < scope.size(); ++p) {
    bool on = scope[p];
    const std::string label = parts[p].node + "  (" + parts[p].mesh + ")##new" + std::to_string(p);
    if (ImGui::Checkbox(label.c_str(), &on))
      for (size_t q = 0; q < parts.size(); ++q)
        if (parts[q].mesh == parts[p].mesh) scope[q] = on;
  }
  if (ImGui::Button("Create") || tapped(GLFW_KEY_ENTER)) {
    before_edit();
    if (auto m = session.add_sculpt_from_rest(scope); !m.empty()) report(m);
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || tapped(GLFW_KEY_ESCAPE)) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

}  // namespace sk::gui
