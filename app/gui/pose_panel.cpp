#include "app/gui/pose_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <cstdio>

#include "app/ui/commands.h"

namespace sk::gui {

void PosePanel::reset(const Document& doc) {
  pose_.set_document(doc);
  shown_ = Positions();
  shown_version_ = 0;
  was_posed_ = false;
  name_.clear();
}

bool PosePanel::update(const ui::DocumentSession& session) {
  const auto now = std::chrono::steady_clock::now();
  pose_.tick(std::chrono::duration<double>(now - last_tick_).count());
  last_tick_ = now;
  const bool switched = pose_.posed() != was_posed_;
  was_posed_ = pose_.posed();
  if (!pose_.posed()) return switched;
  const Positions& p = pose_.positions(session);
  if (pose_.version() == shown_version_ && !switched) return false;
  shown_ = p;
  shown_version_ = pose_.version();
  return true;
}

void PosePanel::draw(const ui::DocumentSession& session, float right, float top, bool locked,
                     const std::function<void()>& before_change) {
  if (!pose_.available()) return;  // no skin or no animation: nothing to pose
  constexpr float kWidth = 330.f;
  ImGui::SetNextWindowPos(ImVec2(right - kWidth - 10, top + 10));
  ImGui::SetNextWindowSize(ImVec2(kWidth, 0));
  ImGui::Begin("Pose", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings);
  ImGui::BeginDisabled(locked);
  const auto& anims = pose_.animations();
  const int current = pose_.animation();
  ImGui::SetNextItemWidth(-90);
  if (ImGui::BeginCombo("Animation", current < 0 ? "(bind pose)" : anims[current].name.c_str())) {
    for (int i = -1; i < static_cast<int>(anims.size()); ++i) {
      if (ImGui::Selectable(i < 0 ? "(bind pose)" : anims[i].name.c_str(), i == current) && i != current) {
        before_change();
        pose_.set_animation(i);
      }
    }
    ImGui::EndCombo();
  }
  if (pose_.posed()) {
    const AnimationInfo& a = anims[current];
    float t = static_cast<float>(pose_.time());
    ImGui::SetNextItemWidth(-90);
    if (ImGui::SliderFloat("Time", &t, static_cast<float>(a.first), static_cast<float>(a.last), "%.2f s")) {
      before_change();
      pose_.set_time(t);
    }
    const std::string play = std::string(pose_.playing() ? "Pause" : "Play") + " (" +
                             ui::shortcut_text(ui::command(ui::CommandId::play_pose)) + ")";
    if (ImGui::Button(play.c_str())) toggle_play();
  }
  ImGui::EndDisabled();
  if (pose_.posed()) {
    ImGui::SetNextItemWidth(-90);
    ImGui::InputTextWithHint("Corrective", pose_.default_name(session).c_str(), &name_);
    ImGui::TextDisabled(locked ? "Apply (Enter) stores the fix as this corrective"
                               : "Bandage / Relax edit this pose");
  } else {
    ImGui::TextDisabled("Tools edit the active sculpt in rest");
  }
  ImGui::End();
}

std::string PosePanel::apply(ui::DocumentSession& session, const Positions& fixed, std::string& report) {
  const std::string name = name_.empty() ? pose_.default_name(session) : name_;
  CorrectiveStats stats;
  const std::string m = pose_.apply(session, fixed, name, &stats);
  if (!m.empty()) return m;
  char line[256];
  std::snprintf(line, sizeof line, "corrective '%s' at %s: %d vertices moved, %d near-singular, largest residual %.3g",
                name.c_str(), pose_label(pose_.spec()).c_str(), stats.moved, stats.regularised, stats.max_residual);
  report = line;
  name_.clear();
  return "";
}

}  // namespace sk::gui
