#include "app/ui/commands.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace sk::ui {

namespace {

constexpr int kCtrlShift = kModCtrl | kModShift;

std::vector<Command> make_table() {
  using C = CommandId;
  using M = Menu;
  return {
      {C::open_file, M::file, "Open...", {{'O', kModCtrl}}, "Open a glTF, GLB or OBJ file"},
      {C::save, M::file, "Save", {{'S', kModCtrl}}, "Save in place (asks for a name when that would lose sculpts)"},
      {C::export_gltf, M::file, "Export glTF morph targets...", {{'E', kModCtrl}}, "Save As glTF/GLB with every sculpt as a morph target"},
      {C::transfer, M::file, "Sculpt Transfer...", {{'T', kModCtrl}}, "Refit another character's sculpts onto a target", true},
      {C::quit, M::file, "Quit", {{'Q', kModCtrl}}, "Close sculptkit (asks about unsaved changes)", true},

      {C::undo, M::edit, "Undo", {{'Z', kModCtrl}}, "Undo the last edit"},
      {C::redo, M::edit, "Redo", {{'Z', kCtrlShift}, {'Y', kModCtrl}}, "Redo the undone edit"},
      {C::select_all, M::edit, "Select all", {{'A', kModCtrl}}, "Select every vertex", true},
      {C::clear_selection, M::edit, "Clear selection", {{'D', kModCtrl}}, "Deselect every vertex"},
      {C::invert_selection, M::edit, "Invert selection", {{'I', kModCtrl}}, "Swap selected and unselected weights"},
      {C::grow_selection, M::edit, "Grow selection", {{'G', 0}}, "Grow the selection by one ring of neighbours"},
      {C::shrink_selection, M::edit, "Shrink selection", {{'G', kModShift}}, "Shrink the selection by one ring"},
      {C::select_connected, M::edit, "Select connected part", {{'L', 0}}, "Add the connected part under the cursor"},

      {C::frame, M::view, "Frame selection / mesh", {{'F', 0}}, "Fit the selection (or the mesh) in the view"},
      {C::view_front, M::view, "Front", {{'1', 0}, {key::kp_1, 0}}, "Look along -Z"},
      {C::view_side, M::view, "Side", {{'3', 0}, {key::kp_3, 0}}, "Look along -X"},
      {C::view_top, M::view, "Top", {{'7', 0}, {key::kp_7, 0}}, "Look down -Y"},
      {C::wireframe, M::view, "Wireframe (polygon edges)", {{'W', 0}}, "Draw the polygon edges", true},
      {C::flat_shading, M::view, "Flat shading", {}, "One normal per polygon"},
      {C::selection_overlay, M::view, "Selection overlay", {}, "Tint the painted selection"},
      {C::heat_map, M::view, "Displacement heat map", {{'H', 0}}, "Colour by distance from the rest shape"},

      {C::bandage, M::tools, "Bandage", {{'B', 0}}, "Fill the painted region with the smooth surface"},
      {C::relax, M::tools, "Relax", {{'R', 0}}, "Relax the painted region towards the rest detail"},
      {C::apply_tool, M::tools, "Apply", {{key::enter, 0}, {key::kp_enter, 0}}, "Commit the tool's result into the active sculpt"},
      {C::cancel_tool, M::tools, "Cancel", {{key::escape, 0}}, "Drop the tool's result"},
      {C::live_mode, M::tools, "Live mode", {}, "Re-solve after every dab in a worker thread; the viewport shows the newest result", true},
      {C::symmetry, M::tools, "X symmetry", {{'X', 0}}, "Mirror every dab across the plane; vertices matched by mirrored rest position"},
      {C::brush_smaller, M::tools, "Smaller brush", {{key::left_bracket, 0}}, "Brush radius / 1.2", true},
      {C::brush_larger, M::tools, "Larger brush", {{key::right_bracket, 0}}, "Brush radius x 1.2"},

      {C::hide_part, M::view, "Hide / show part", {{'H', kModCtrl}}, "Hide the part picked in the Parts panel, or show it again"},
      {C::isolate_part, M::view, "Isolate part", {{key::slash, 0}}, "Show only the picked part; again to show every part"},
      {C::lock_part, M::view, "Lock / unlock mesh", {{'L', kModCtrl}}, "Keep the picked part's mesh (every instance) out of painting, selection and tools"},
      {C::show_all_parts, M::view, "Show all parts", {{'H', kCtrlShift}}, "Show every hidden part"},
      {C::play_pose, M::tools, "Play / pause pose", {{'P', 0}}, "Play the chosen animation of a skinned character (Pose window)", true},
  };
}

std::string key_name(int k) {
  switch (k) {
    case key::enter: return "Enter";
    case key::kp_enter: return "Num Enter";
    case key::escape: return "Esc";
    case key::left: return "Left";
    case key::right: return "Right";
    case key::kp_1: return "Num1";
    case key::kp_3: return "Num3";
    case key::kp_7: return "Num7";
    default: return std::string(1, static_cast<char>(k));
  }
}

std::string chord_text(const KeyChord& c) {
  std::string s;
  if (c.mods & kModCtrl) s += "Ctrl+";
  if (c.mods & kModShift) s += "Shift+";
  return s + key_name(c.key);
}

}  // namespace

const std::vector<Command>& command_table() {
  static const std::vector<Command> table = make_table();
  return table;
}

const Command& command(CommandId id) {
  for (const Command& c : command_table())
    if (c.id == id) return c;
  throw std::logic_error("command missing from the table");
}

std::vector<const Command*> menu_commands(Menu menu) {
  std::vector<const Command*> out;
  for (const Command& c : command_table())
    if (c.menu == menu) out.push_back(&c);
  return out;
}

std::string shortcut_text(const Command& c) {
  std::string s;
  for (const KeyChord& chord : c.keys) s += (s.empty() ? "" : " / ") + chord_text(chord);
  return s;
}

std::string keysym(const KeyChord& chord) {
  std::string s;
  if (chord.mods & kModCtrl) s += "ctrl+";
  if (chord.mods & kModShift) s += "shift+";
  switch (chord.key) {
    case key::enter: return s + "Return";
    case key::kp_enter: return s + "KP_Enter";
    case key::escape: return s + "Escape";
    case key::left: return s + "Left";
    case key::right: return s + "Right";
    case key::kp_1: return s + "KP_1";
    case key::kp_3: return s + "KP_3";
    case key::kp_7: return s + "KP_7";
    case key::left_bracket: return s + "bracketleft";
    case key::right_bracket: return s + "bracketright";
    case key::slash: return s + "slash";
    default: return s + static_cast<char>(std::tolower(chord.key));
  }
}

std::optional<CommandId> command_for_key(int key, int mods) {
  mods &= kModCtrl | kModShift;
  for (const int try_mods : {mods, mods & ~kModShift})
    for (const Command& c : command_table())
      if (std::find(c.keys.begin(), c.keys.end(), KeyChord{key, try_mods}) != c.keys.end()) return c.id;
  return std::nullopt;
}

std::vector<std::string> help_lines() {
  std::vector<std::string> lines;
  for (const Command& c : command_table()) {
    const std::string keys = shortcut_text(c);
    lines.push_back(std::string(c.label) + (keys.empty() ? "" : ": " + keys) + " - " + c.help);
  }
  return lines;
}

void CommandSet::bind(CommandId id, Binding binding) {
  for (auto& [bound_id, b] : bindings_)
    if (bound_id == id) {
      b = std::move(binding);
      return;
    }
  bindings_.emplace_back(id, std::move(binding));
}

const CommandSet::Binding* CommandSet::find(CommandId id) const {
  for (const auto& [bound_id, b] : bindings_)
    if (bound_id == id) return &b;
  return nullptr;
}

bool CommandSet::bound(CommandId id) const { return find(id) && find(id)->run; }

bool CommandSet::enabled(CommandId id) const {
  const Binding* b = find(id);
  return b && b->run && (!b->enabled || b->enabled());
}

std::optional<bool> CommandSet::checked(CommandId id) const {
  const Binding* b = find(id);
  if (!b || !b->checked) return std::nullopt;
  return b->checked();
}

bool CommandSet::run(CommandId id) {
  if (!enabled(id)) return false;
  find(id)->run();
  return true;
}

bool CommandSet::handle_key(int key, int mods) {
  const auto id = command_for_key(key, mods);
  return id && run(*id);
}

}  // namespace sk::ui
