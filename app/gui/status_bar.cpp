#include "app/gui/status_bar.h"

#include <imgui.h>

#include <cstdio>

namespace sk::gui {

void StatusBar::say(const std::string& message) {
  message_ = message;
  std::printf("sculptkit: %s\n", message.c_str());
  std::fflush(stdout);
}

void StatusBar::draw(const ui::DocumentSession& session, const ui::LiveTool& tool, bool symmetry, double frame_ms,
                     float height) const {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, io.DisplaySize.y - height));
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, height));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 4));
  ImGui::Begin("Status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
  const Document& doc = session.document();
  const Topology& t = *doc.topology;
  const int active = session.active_sculpt();
  const std::string shape = active < 0 ? "rest" : doc.sculpts[active].name;
  const std::string solve = tool.status().text();
  ImGui::Text("%d verts  %d faces (%d quads)  %zu sculpts%s | %s | %s%s | %s%sframe %.1f ms | %s",
              t.num_vertices(), t.num_faces(), num_quads_, doc.sculpts.size(), session.modified() ? " *" : "",
              shape.c_str(), ui::tool_name(tool.kind()), symmetry ? " +X sym" : "", solve.c_str(),
              solve.empty() ? "" : " | ", frame_ms, message_.c_str());
  ImGui::End();
  ImGui::PopStyleVar();
}

}  // namespace sk::gui
