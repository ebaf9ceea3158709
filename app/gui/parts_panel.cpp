#include "app/gui/parts_panel.h"

#include <imgui.h>

#include "app/gui/widgets.h"
#include "app/ui/parts_state.h"

namespace sk::gui {

void PartsPanel::draw(const ui::DocumentSession& session, ui::CommandSet& commands, float right, float bottom) {
  ImGui::SetNextWindowPos(ImVec2(right, bottom), ImGuiCond_Always, ImVec2(1, 1));
  ImGui::SetNextWindowSize(ImVec2(340, 0));
  ImGui::Begin("Parts", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings);
  draw_rows(session, commands);
  ImGui::End();
}

void PartsPanel::draw_rows(const ui::DocumentSession& session, ui::CommandSet& commands) {
  const std::vector<Part>& parts = session.parts();
  const ui::PartsState& state = session.parts_state();
  const int active = session.active_sculpt();
  const std::string sculpt = active < 0 ? "" : session.document().sculpts[static_cast<size_t>(active)].name;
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
    if (ImGui::Selectable(row.c_str(), picked_ == p)) picked_ = p;
    if (greyed[p]) ImGui::PopStyleColor();
  }
  ImGui::EndChild();
  command_button(commands, "Hide", ui::CommandId::hide_part, false);
  command_button(commands, "Isolate", ui::CommandId::isolate_part, true);
  command_button(commands, "Lock", ui::CommandId::lock_part, true);
  command_button(commands, "Show all", ui::CommandId::show_all_parts, true);
}

bool PartsPanel::has_pick(const ui::DocumentSession& session) const {
  return picked_ < static_cast<int>(session.parts().size());
}

void PartsPanel::pick_under_cursor(const ui::DocumentSession& session, const std::optional<RayHit>& hover) {
  if (!hover) return;
  const std::vector<int> part_of = vertex_parts(session.parts(), session.num_vertices());
  if (const int p = part_of[static_cast<size_t>(hover->vertex)]; p >= 0) picked_ = p;
}

std::string PartsPanel::report(const ui::DocumentSession& session) {
  const std::vector<Part>& parts = session.parts();
  const ui::PartsState& state = session.parts_state();
  std::string hidden, locked;
  for (size_t p = 0; p < parts.size(); ++p) {
    if (state.hidden[p]) hidden += (hidden.empty() ? "" : ", ") + parts[p].node;
    if (state.locked[p]) locked += (locked.empty() ? "" : ", ") + parts[p].node;
  }
  return "parts: hidden " + (hidden.empty() ? std::string("none") : hidden) + "; locked " +
         (locked.empty() ? std::string("none") : locked);
}

}  // namespace sk::gui
