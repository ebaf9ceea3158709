#include "app/gui/tool_panel.h"

#include <imgui.h>

#include <string>

#include "app/gui/widgets.h"
#include "core/mesh/brush_settings.h"

namespace sk::gui {

void ToolPanel::draw(ui::BrushController& brush, ui::CommandSet& commands, const ui::LiveTool& tool) {
  draw_brush_section(brush, commands);
  const bool tool_running = tool.kind() != ui::ToolKind::none;
  if (ImGui::CollapsingHeader("Bandage  (B)", ImGuiTreeNodeFlags_DefaultOpen)) {
    draw_bandage_settings();
    draw_tool_buttons(ui::ToolKind::bandage, commands, tool);
  }
  if (ImGui::CollapsingHeader("Relax  (R)", ImGuiTreeNodeFlags_DefaultOpen)) {
    draw_relax_settings();
    draw_tool_buttons(ui::ToolKind::relax, commands, tool);
  }
  ImGui::Checkbox("Live mode", &settings_.live);
  command_tooltip(ui::CommandId::live_mode);
  if (tool_running && !tool.last_note().empty())
    ImGui::TextDisabled("%s", tool.last_note().c_str());
}

void ToolPanel::draw_brush_section(ui::BrushController& brush, ui::CommandSet& commands) {
  if (!ImGui::CollapsingHeader("Selection brush", ImGuiTreeNodeFlags_DefaultOpen)) return;
  double radius = brush.radius_px();
  if (setting_slider("Radius px", brush_settings::radius_px, radius, "%.0f",
                     ImGuiSliderFlags_Logarithmic))
    brush.set_radius_px(radius);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Brush radius on screen (%s and %s)",
                      ui::shortcut_text(ui::command(ui::CommandId::brush_smaller)).c_str(),
                      ui::shortcut_text(ui::command(ui::CommandId::brush_larger)).c_str());
  setting_slider("Strength", brush_settings::strength, brush.strength);
  int falloff = static_cast<int>(brush.falloff);
  if (setting_combo("Falloff", brush_settings::falloff, falloff)) brush.falloff = static_cast<Falloff>(falloff);
  ImGui::Checkbox("Symmetry", &brush.symmetry);
  command_tooltip(ui::CommandId::symmetry);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  ImGui::Combo("##axis", &brush.symmetry_axis, "X plane\0Y plane\0Z plane\0");
  command_button(commands, "Grow", ui::CommandId::grow_selection, false);
  command_button(commands, "Shrink", ui::CommandId::shrink_selection, true);
  command_button(commands, "Invert", ui::CommandId::invert_selection, true);
  command_button(commands, "Clear", ui::CommandId::clear_selection, true);
  ImGui::TextDisabled("Ctrl subtracts, Shift smooths");
}

void ToolPanel::draw_bandage_settings() {
  BandageOptions& bandage = settings_.bandage;
  setting_slider("Continuity", bandage_settings::power, bandage.power,
                 bandage.power == 1 ? "C0 membrane" : bandage.power == 2 ? "C1 thin plate" : "C2");
  tooltip("Power of the Laplacian: 2 (thin plate) is smooth across the selection border");
  int lap = static_cast<int>(bandage.laplacian);
  if (ImGui::Combo("Laplacian", &lap, "polygon (cotan on triangles)\0uniform\0"))
    bandage.laplacian = static_cast<LaplacianKind>(lap);
  ImGui::Checkbox("Keep volume", &bandage.keep_volume);
  tooltip("Inflate the fill smoothly so the part gets its rest volume back");
}

void ToolPanel::draw_relax_settings() {
  RelaxOptions& relax = settings_.relax;
  setting_slider("Iterations", relax_settings::iterations, relax.iterations);
  setting_slider("Step", relax_settings::step, relax.step);
  setting_slider("Rest influence", relax_settings::alpha, relax.alpha);
  tooltip("1 restores the rest detail (rotated), 0 is span-aware smoothing");
  setting_slider("Volume", relax_settings::volume, relax.volume);
  ImGui::Checkbox("Pin selection border", &relax.pin_border);
  bool implicit = relax.solver == RelaxSolver::implicit_local_global;
  if (ImGui::Checkbox("Implicit solve", &implicit))
    relax.solver = implicit ? RelaxSolver::implicit_local_global : RelaxSolver::explicit_sweeps;
  tooltip("Reaches the fixed point at once (slid edge loops); costs a factorization per region");
}

// Start / Re-solve, Apply and Cancel of one tool, with its state.
void ToolPanel::draw_tool_buttons(ui::ToolKind kind, ui::CommandSet& commands, const ui::LiveTool& tool) {
  const bool active = tool.kind() == kind;
  const char* name = ui::tool_name(kind);
  const ui::CommandId start = kind == ui::ToolKind::bandage ? ui::CommandId::bandage : ui::CommandId::relax;
  const std::string run_label = std::string(active ? "Re-solve" : "Start") + "##" + name;
  command_button(commands, run_label.c_str(), start, false);
  ImGui::SameLine();
  ImGui::BeginDisabled(!active || !tool.preview());
  if (ImGui::Button((std::string("Apply##") + name).c_str())) commands.run(ui::CommandId::apply_tool);
  ImGui::EndDisabled();
  command_tooltip(ui::CommandId::apply_tool);
  ImGui::SameLine();
  ImGui::BeginDisabled(!active);
  if (ImGui::Button((std::string("Cancel##") + name).c_str())) commands.run(ui::CommandId::cancel_tool);
  ImGui::EndDisabled();
  command_tooltip(ui::CommandId::cancel_tool);
  if (active) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1, 0.6f, 0.2f, 1), tool.busy() ? "solving" : "live");
  }
}

}  // namespace sk::gui
