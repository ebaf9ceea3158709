// The app's commands in one table: each is written once with its key chords, menu, label and help
// text, and the keyboard shortcuts, the menus, the Help menu and the tooltips are all read from it.
// Headless: the window layer binds an action (and optionally enabled/checked state) to each id.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace sk::ui {

// Key codes and modifier bits are GLFW's (printable keys are their upper-case ASCII codes), so
// the window layer passes its key events through unchanged; app/gui checks the match at compile
// time.
namespace key {
inline constexpr int enter = 257, escape = 256, right = 262, left = 263;
inline constexpr int kp_1 = 321, kp_3 = 323, kp_7 = 327, kp_enter = 335;
inline constexpr int left_bracket = '[', right_bracket = ']', slash = '/';
}  // namespace key
inline constexpr int kModShift = 0x1, kModCtrl = 0x2;

struct KeyChord {
  int key = 0;
  int mods = 0;  // kModShift | kModCtrl
  bool operator==(const KeyChord&) const = default;
};

enum class Menu { file, edit, view, tools };

enum class CommandId {
  open_file, save, export_gltf, transfer, quit,
  undo, redo, select_all, clear_selection, invert_selection, grow_selection, shrink_selection,
  select_connected,
  frame, view_front, view_side, view_top, wireframe, flat_shading, selection_overlay, heat_map,
  bandage, relax, apply_tool, cancel_tool, live_mode, symmetry, brush_smaller, brush_larger,
  hide_part, isolate_part, lock_part, show_all_parts, play_pose,
};

struct Command {
  CommandId id;
  Menu menu;
  const char* label;           // menu text
  std::vector<KeyChord> keys;  // the first is shown in menus; the others are alternatives
  const char* help;            // tooltip and Help text
  bool separator_before = false;
};

// Every command, in menu order.
const std::vector<Command>& command_table();
const Command& command(CommandId id);
// The commands of one menu, in order.
std::vector<const Command*> menu_commands(Menu menu);
// "Ctrl+Shift+Z", "1 / Num1" (every chord), "" without keys.
std::string shortcut_text(const Command& c);
// X keysym spelling of a chord as xdotool takes it: "ctrl+shift+z", "bracketleft", "KP_Enter".
std::string keysym(const KeyChord& chord);
// The command a key press triggers: an exact chord, else the same chord with Shift ignored (so
// Shift+B still starts Bandage while Shift+G shrinks). Other modifier bits are ignored.
std::optional<CommandId> command_for_key(int key, int mods);
// One line per command for the Help menu: "Label: shortcut - help".
std::vector<std::string> help_lines();

// The actions the window layer binds to the table.
class CommandSet {
 public:
  struct Binding {
    std::function<void()> run;
    std::function<bool()> enabled;  // empty: always enabled
    std::function<bool()> checked;  // empty: not a toggle
  };
  void bind(CommandId id, Binding binding);
  bool bound(CommandId id) const;
  bool enabled(CommandId id) const;
  // nullopt for commands that are not toggles.
  std::optional<bool> checked(CommandId id) const;
  // Runs the command if bound and enabled; true when it ran.
  bool run(CommandId id);
  // Runs the command of a key press (see command_for_key); true when one ran.
  bool handle_key(int key, int mods);

 private:
  const Binding* find(CommandId id) const;
  std::vector<std::pair<CommandId, Binding>> bindings_;
};

}  // namespace sk::ui
