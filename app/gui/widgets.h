// The ImGui widgets every panel shares: tooltips (a command's shows its shortcut), buttons that
// run a command, and sliders and combos over core's settings tables.
#pragma once
#include <imgui.h>

#include "app/ui/commands.h"
#include "core/base/settings.h"

namespace sk::gui {

// A tooltip for the widget just drawn.
void tooltip(const char* text);
// The command's help text and shortcut, for the widget just drawn.
void command_tooltip(ui::CommandId id);
// A button that runs the command (on the same line as the widget before it when `same_line`).
void command_button(ui::CommandSet& commands, const char* label, ui::CommandId id, bool same_line);

// A slider over the setting's soft range. A Ctrl+click typed value is kept up to the table's
// limits: ImGui does not clamp typed values without AlwaysClamp. True when the value changed.
bool setting_slider(const char* label, const Setting& s, int& value, const char* format = "%d");
bool setting_slider(const char* label, const Setting& s, double& value, const char* format = "%.3f",
                    ImGuiSliderFlags flags = ImGuiSliderFlags_None);
// A combo over a choice setting's names.
bool setting_combo(const char* label, const Setting& s, int& index);

}  // namespace sk::gui
