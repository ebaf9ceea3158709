// The top of the Tools window: the selection brush, Bandage and Relax with their settings and
// Start / Re-solve, Apply and Cancel, and live mode. It owns the tool settings and when live mode
// re-solves; its buttons run the command table's commands.
#pragma once
#include "app/ui/brush_controller.h"
#include "app/ui/commands.h"
#include "app/ui/document_session.h"
#include "app/ui/live_resolve.h"
#include "app/ui/live_tool.h"

namespace sk::gui {

class ToolPanel {
 public:
  // Call inside the Tools window every frame.
  void draw(ui::BrushController& brush, ui::CommandSet& commands, const ui::LiveTool& tool);
  ui::ToolSettings& settings() { return settings_; }

  // The tool was just asked to solve the session's selection (Start / Re-solve).
  void requested(const ui::DocumentSession& session) { live_resolve_.requested(session); }
  // Once per frame: in live mode, one solve for whatever changed the selection (strokes,
  // shortcuts, menus) of `shape` (the active shape when null). True when it queued one.
  bool resolve_live(const ui::DocumentSession& session, ui::LiveTool& tool, const Positions* shape) {
    return live_resolve_.tick(session, tool, settings_, shape);
  }

 private:
  void draw_brush_section(ui::BrushController& brush, ui::CommandSet& commands);
  void draw_bandage_settings();
  void draw_relax_settings();
  void draw_tool_buttons(ui::ToolKind kind, ui::CommandSet& commands, const ui::LiveTool& tool);

  ui::ToolSettings settings_;
  ui::LiveResolve live_resolve_;
};

}  // namespace sk::gui
