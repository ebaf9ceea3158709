// The command table: every key chord triggers exactly one command, every command is in a menu and
// in the Help text, and key presses dispatch through the bound actions with the app's modifier rules.
#include <gtest/gtest.h>

#include <set>

#include "app/ui/commands.h"

namespace {

using sk::ui::CommandId;
using sk::ui::kModCtrl;
using sk::ui::kModShift;

TEST(UiCommands, EveryChordIsUniqueAndLeadsBackToItsCommand) {
  std::set<std::pair<int, int>> seen;
  for (const sk::ui::Command& c : sk::ui::command_table())
    for (const sk::ui::KeyChord& k : c.keys) {
      EXPECT_TRUE(seen.insert({k.key, k.mods}).second) << c.label << ": " << sk::ui::keysym(k);
      EXPECT_EQ(sk::ui::command_for_key(k.key, k.mods), c.id) << c.label;
    }
  EXPECT_GE(seen.size(), 30u);
}

TEST(UiCommands, EveryCommandIsInExactlyOneMenu) {
  std::multiset<CommandId> in_menus;
  for (auto menu : {sk::ui::Menu::file, sk::ui::Menu::edit, sk::ui::Menu::view, sk::ui::Menu::tools})
    for (const sk::ui::Command* c : sk::ui::menu_commands(menu)) in_menus.insert(c->id);
  EXPECT_EQ(in_menus.size(), sk::ui::command_table().size());
  for (const sk::ui::Command& c : sk::ui::command_table()) {
    EXPECT_EQ(in_menus.count(c.id), 1u) << c.label;
    EXPECT_EQ(sk::ui::command(c.id).label, c.label);
  }
}

TEST(UiCommands, HelpListsEveryCommandWithItsShortcut) {
  const auto lines = sk::ui::help_lines();
  for (const sk::ui::Command& c : sk::ui::command_table()) {
    const std::string keys = sk::ui::shortcut_text(c);
    int found = 0;
    for (const std::string& line : lines)
      if (line.rfind(c.label, 0) == 0 && line.find(keys) != std::string::npos &&
          line.find(c.help) != std::string::npos)
        ++found;
    EXPECT_EQ(found, 1) << c.label;
  }
  EXPECT_EQ(sk::ui::shortcut_text(sk::ui::command(CommandId::redo)), "Ctrl+Shift+Z / Ctrl+Y");
  EXPECT_EQ(sk::ui::shortcut_text(sk::ui::command(CommandId::view_front)), "1 / Num1");
  EXPECT_EQ(sk::ui::shortcut_text(sk::ui::command(CommandId::live_mode)), "");
}

TEST(UiCommands, KeysymsAreXdotoolSpellings) {
  EXPECT_EQ(sk::ui::keysym({'Z', kModCtrl | kModShift}), "ctrl+shift+z");
  EXPECT_EQ(sk::ui::keysym({sk::ui::key::left_bracket, 0}), "bracketleft");
  EXPECT_EQ(sk::ui::keysym({sk::ui::key::kp_enter, 0}), "KP_Enter");
  EXPECT_EQ(sk::ui::keysym({sk::ui::key::escape, 0}), "Escape");
  EXPECT_EQ(sk::ui::keysym({'1', 0}), "1");
}

TEST(UiCommands, ShiftFallsBackOnlyWhenNoExactChordExists) {
  EXPECT_EQ(sk::ui::command_for_key('G', 0), CommandId::grow_selection);
  EXPECT_EQ(sk::ui::command_for_key('G', kModShift), CommandId::shrink_selection);
  EXPECT_EQ(sk::ui::command_for_key('B', kModShift), CommandId::bandage);
  EXPECT_EQ(sk::ui::command_for_key('Z', kModCtrl), CommandId::undo);
  EXPECT_EQ(sk::ui::command_for_key('Z', kModCtrl | kModShift), CommandId::redo);
  EXPECT_EQ(sk::ui::command_for_key('S', kModCtrl | kModShift), CommandId::save);
  EXPECT_EQ(sk::ui::command_for_key('B', kModCtrl), std::nullopt);  // Ctrl never falls back to plain
  EXPECT_EQ(sk::ui::command_for_key('G', kModCtrl), std::nullopt);
  EXPECT_EQ(sk::ui::command_for_key('B', 0x4), CommandId::bandage);  // Alt is not part of a chord
  EXPECT_EQ(sk::ui::command_for_key('K', 0), std::nullopt);
}

TEST(UiCommands, KeyPressesRunTheBoundActionOnlyWhenEnabled) {
  sk::ui::CommandSet set;
  int undone = 0, redone = 0;
  bool can_undo = false, wire = false;
  set.bind(CommandId::undo, {[&] { ++undone; }, [&] { return can_undo; }, {}});
  set.bind(CommandId::redo, {[&] { ++redone; }, {}, {}});
  set.bind(CommandId::wireframe, {[&] { wire = !wire; }, {}, [&] { return wire; }});
  EXPECT_FALSE(set.handle_key('Z', kModCtrl));
  can_undo = true;
  EXPECT_TRUE(set.handle_key('Z', kModCtrl));
  EXPECT_TRUE(set.handle_key('Y', kModCtrl));
  EXPECT_TRUE(set.handle_key('Z', kModCtrl | kModShift));
  EXPECT_FALSE(set.handle_key('B', 0));  // in the table but not bound
  EXPECT_FALSE(set.handle_key('K', 0));  // not in the table
  EXPECT_EQ(undone, 1);
  EXPECT_EQ(redone, 2);
  EXPECT_EQ(set.checked(CommandId::wireframe), false);
  EXPECT_TRUE(set.handle_key('W', 0));
  EXPECT_EQ(set.checked(CommandId::wireframe), true);
  EXPECT_EQ(set.checked(CommandId::undo), std::nullopt);
  EXPECT_FALSE(set.bound(CommandId::bandage));
}

}  // namespace
