// Recent files, the file browser and the unsaved-changes prompt.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/ui/file_browser.h"
#include "app/ui/recent_files.h"
#include "tests/support/test_support.h"
#include "app/ui/unsaved_prompt.h"

namespace {

TEST(UiFiles, RecentFilesNewestFirstNoDuplicatesCapped) {
  sk::ui::RecentFiles r(3);
  r.add("a");
  r.add("b");
  r.add("a");
  EXPECT_EQ(r.paths(), (std::vector<std::string>{"a", "b"}));
  r.add("c");
  r.add("d");
  EXPECT_EQ(r.paths(), (std::vector<std::string>{"d", "c", "a"}));
  const std::string file = sk::test::make_temp_dir("ui_recent") + "/sub/recent.txt";
  r.save(file);
  sk::ui::RecentFiles loaded(3);
  loaded.load(file);
  EXPECT_EQ(loaded.paths(), r.paths());
  sk::ui::RecentFiles missing;
  missing.load(file + ".none");
  EXPECT_TRUE(missing.paths().empty());
}

TEST(UiFiles, BrowserListsFoldersFirstAndFiltersExtensions) {
  namespace fs = std::filesystem;
  const std::string dir = sk::test::make_temp_dir("ui_browser");
  fs::create_directories(dir + "/zeta");
  for (const char* name : {"b.GLB", "a.gltf", "notes.txt", ".hidden.glb"}) std::ofstream(dir + "/" + name) << "x";
  sk::ui::FileBrowser b({".gltf", ".glb", ".obj"});
  ASSERT_EQ(b.open(dir), "");
  ASSERT_EQ(b.entries().size(), 3u);
  EXPECT_TRUE(b.entries()[0].is_directory);
  EXPECT_EQ(b.entries()[0].name, "zeta");
  EXPECT_EQ(b.entries()[1].name, "a.gltf");
  EXPECT_EQ(b.entries()[2].name, "b.GLB");
  EXPECT_EQ(b.activate(b.entries()[2]), "");
  EXPECT_EQ(b.chosen_path(), (fs::path(dir) / "b.GLB").lexically_normal().string());
  ASSERT_EQ(b.activate(b.entries()[0]), "");
  EXPECT_EQ(fs::path(b.folder()).filename(), "zeta");
  ASSERT_EQ(b.up(), "");
  EXPECT_EQ(fs::path(b.folder()), fs::path(dir).lexically_normal());
  EXPECT_NE(b.open(dir + "/does-not-exist"), "");
  EXPECT_EQ(fs::path(b.folder()), fs::path(dir).lexically_normal());  // unchanged on error
  // Opening a file path shows its folder and selects it.
  ASSERT_EQ(b.open(dir + "/a.gltf"), "");
  EXPECT_EQ(b.file_name, "a.gltf");
}

TEST(UiFiles, UnsavedPromptOnlyWhenModified) {
  sk::ui::UnsavedPrompt p;
  EXPECT_TRUE(p.request({sk::ui::PendingAction::quit, ""}, false));
  EXPECT_FALSE(p.open());
  EXPECT_FALSE(p.request({sk::ui::PendingAction::open_file, "x.glb"}, true));
  EXPECT_TRUE(p.open());
  auto cancel = p.resolve(sk::ui::PromptChoice::cancel);
  EXPECT_FALSE(cancel.action);
  EXPECT_FALSE(p.open());
  p.request({sk::ui::PendingAction::open_file, "x.glb"}, true);
  auto save = p.resolve(sk::ui::PromptChoice::save);
  ASSERT_TRUE(save.action);
  EXPECT_TRUE(save.save_first);
  EXPECT_EQ(save.action->path, "x.glb");
  p.request({sk::ui::PendingAction::quit, ""}, true);
  auto discard = p.resolve(sk::ui::PromptChoice::discard);
  ASSERT_TRUE(discard.action);
  EXPECT_FALSE(discard.save_first);
  EXPECT_EQ(discard.action->kind, sk::ui::PendingAction::quit);
}

}  // namespace
