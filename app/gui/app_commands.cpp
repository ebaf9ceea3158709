// The actions, enabled states and toggles behind the command table (app/ui/commands.h).
#include "app/gui/app.h"

namespace sk::gui {

void App::bind_commands() {
  using C = ui::CommandId;
  auto on = [this](C id, std::function<void()> run, std::function<bool()> enabled = {}) {
    commands_.bind(id, {std::move(run), std::move(enabled), {}});
  };
  auto toggle = [this](C id, bool& flag) {
    commands_.bind(id, {[&flag] { flag = !flag; }, {}, [&flag] { return flag; }});
  };
  const auto tool_running = [this] { return tool_.kind() != ui::ToolKind::none; };

  on(C::open_file, [this] { request({ui::PendingAction::open_file, ""}); });
  on(C::save, [this] { save(); });
  on(C::export_gltf, [this] { files_.open(FilePurpose::save_as); });
  on(C::transfer, [this] { transfer_.open(); });
  on(C::quit, [this] { request({ui::PendingAction::quit, ""}); });

  on(C::undo, [this] { undo(); }, [this] { return session_->history().can_undo(); });
  on(C::redo, [this] { redo(); }, [this] { return session_->history().can_redo(); });
  on(C::select_all, [this] { select_all(true); });
  on(C::clear_selection, [this] { select_all(false); });
  on(C::invert_selection, [this] { invert(); });
  on(C::grow_selection, [this] { grow(true); });
  on(C::shrink_selection, [this] { grow(false); });
  on(C::select_connected, [this] { select_connected_under_cursor(); });

  ui::OrbitCamera& camera = viewport_->camera();
  render::DrawOptions& draw = viewport_->draw_options();
  on(C::frame, [this] { frame_view(); });
  on(C::view_front, [&camera] { camera.set_preset(ui::ViewPreset::front); });
  on(C::view_side, [&camera] { camera.set_preset(ui::ViewPreset::right); });
  on(C::view_top, [&camera] { camera.set_preset(ui::ViewPreset::top); });
  toggle(C::wireframe, draw.wireframe);
  toggle(C::flat_shading, draw.flat_shading);
  toggle(C::selection_overlay, draw.show_selection);
  toggle(C::heat_map, viewport_->heat_map());

  on(C::bandage, [this] { start_tool(ui::ToolKind::bandage); });
  on(C::relax, [this] { start_tool(ui::ToolKind::relax); });
  on(C::apply_tool, [this] { apply_tool(); }, tool_running);
  on(C::cancel_tool, [this] { cancel_tool(); }, tool_running);
  toggle(C::live_mode, tool_panel_.settings().live);
  toggle(C::symmetry, stroke_.brush().symmetry);
  on(C::brush_smaller, [this] { stroke_.brush().smaller(); });
  on(C::brush_larger, [this] { stroke_.brush().larger(); });

  const auto has_part = [this] { return parts_panel_.has_pick(*session_); };
  auto part_command = [&](C id, auto change) {
    on(id, [this, change] {
         parts_panel_.pick_under_cursor(*session_, stroke_.hover());
         session_->set_parts_state(change(session_->parts(), session_->parts_state(), parts_panel_.picked()));
         status(PartsPanel::report(*session_));
       }, has_part);
  };
  part_command(C::hide_part, [](const auto&, ui::PartsState s, int p) { return ui::toggle_hidden(std::move(s), p); });
  part_command(C::isolate_part, [](const auto&, ui::PartsState s, int p) { return ui::isolate(std::move(s), p); });
  part_command(C::lock_part, [](const auto& parts, ui::PartsState s, int p) { return ui::toggle_locked(parts, std::move(s), p); });
  part_command(C::show_all_parts, [](const auto&, ui::PartsState s, int) { return ui::show_all(std::move(s)); });
  on(C::play_pose, [this] { pose_.toggle_play(); }, [this, tool_running] { return pose_.can_play() && !tool_running(); });
}

}  // namespace sk::gui
