#include "app/gui/widgets.h"

#include <algorithm>
#include <string>

namespace sk::gui {

namespace {

float accepted(const Setting& s, float value) {
  const double low = s.min_exclusive ? s.soft_min : s.min;
  return static_cast<float>(std::clamp(static_cast<double>(value), low, s.max));
}

}  // namespace

void tooltip(const char* text) {
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

void command_tooltip(ui::CommandId id) {
  if (!ImGui::IsItemHovered()) return;
  const ui::Command& c = ui::command(id);
  const std::string keys = ui::shortcut_text(c);
  if (keys.empty()) ImGui::SetTooltip("%s", c.help);
  else ImGui::SetTooltip("%s (%s)", c.help, keys.c_str());
}

void command_button(ui::CommandSet& commands, const char* label, ui::CommandId id, bool same_line) {
  if (same_line) ImGui::SameLine();
  if (ImGui::Button(label)) commands.run(id);
  command_tooltip(id);
}

bool setting_slider(const char* label, const Setting& s, int& value, const char* format) {
  if (!ImGui::SliderInt(label, &value, static_cast<int>(s.soft_min), static_cast<int>(s.soft_max),
                        format))
    return false;
  value = static_cast<int>(accepted(s, static_cast<float>(value)));
  return true;
}

bool setting_slider(const char* label, const Setting& s, double& value, const char* format,
                    ImGuiSliderFlags flags) {
  float shown = static_cast<float>(value);
  if (!ImGui::SliderFloat(label, &shown, static_cast<float>(s.soft_min),
                          static_cast<float>(s.soft_max), format, flags))
    return false;
  value = accepted(s, shown);
  return true;
}

bool setting_combo(const char* label, const Setting& s, int& index) {
  auto name = [](void* data, int i, const char** text) {
    *text = static_cast<const Setting*>(data)->name_of(i);
    return true;
  };
  return ImGui::Combo(label, &index, name, const_cast<Setting*>(&s), s.choice_count);
}

}  // namespace sk::gui
