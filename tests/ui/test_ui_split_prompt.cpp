// SplitPrompt: Save/Export of a painted edit that moves two instances of one shared glTF mesh
// differently asks (naming mesh, nodes and shape), then splits them or writes nothing.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "app/ui/split_prompt.h"
#include "core/base/atomic_file.h"
#include "core/io/gltf/gltf.h"
#include "core/io/gltf/json_keep.h"
#include "tests/io/gltf/scene_fixture.h"
#include "tests/support/test_support.h"

namespace {

namespace fs = std::filesystem;
using sk::ui::SplitChoice;
using sk::ui::SplitPrompt;

nlohmann::json file_json(const std::string& path) {
  return nlohmann::json::parse(sk::split_gltf(sk::read_file_bytes(path), path).json);
}

// The character's eyes (one mesh "Eye", nodes EyeL and EyeR) blink differently.
sk::Document eyes_blinking_differently(const std::string& input) {
  sk::Document doc = sk::load_document(input);
  sk::Positions blink = doc.sculpt_positions(doc.find_sculpt("blink"));
  for (const sk::GltfPartInfo& part : sk::gltf_parts(doc)) {
    if (part.node == "EyeL") blink.middleRows(part.first_vertex, part.vertex_count).col(1).array() += 0.02;
    if (part.node == "EyeR") blink.middleRows(part.first_vertex, part.vertex_count).col(0).array() += 0.01;
  }
  doc.set_sculpt_positions(doc.find_sculpt("blink"), blink);
  return doc;
}

TEST(UiSplitPrompt, InstancesEditedDifferentlyAskNamingMeshNodesAndShapeAndWriteNothing) {
  const std::string dir = sk::test::make_temp_dir("ui-split-ask");
  const sk::Document doc = eyes_blinking_differently(sk::test::character_scene().write(dir + "/in.gltf"));
  SplitPrompt prompt;
  sk::SaveOptions options;
  options.instances = sk::GltfInstances::first;  // what the caller passes is not what decides
  const std::string out = dir + "/out.glb";
  EXPECT_FALSE(prompt.save(doc, out, options).has_value());
  ASSERT_TRUE(prompt.open());
  EXPECT_FALSE(fs::exists(out));
  const std::string& q = prompt.pending()->question;
  for (const char* name : {"'Eye'", "'EyeL'", "'EyeR'", "'blink'"}) EXPECT_NE(q.find(name), std::string::npos) << q;
  EXPECT_EQ(q.find('\n'), std::string::npos);

  EXPECT_FALSE(prompt.resolve(SplitChoice::cancel, doc).has_value());
  EXPECT_FALSE(prompt.open());
  EXPECT_FALSE(fs::exists(out));
}

TEST(UiSplitPrompt, SplitWritesTheEditedInstanceAsItsOwnMeshKeepingBothEdits) {
  const std::string dir = sk::test::make_temp_dir("ui-split-do");
  const std::string input = sk::test::character_scene().write(dir + "/in.gltf");
  const sk::Document doc = eyes_blinking_differently(input);
  SplitPrompt prompt;
  const std::string out = dir + "/out.gltf";
  ASSERT_FALSE(prompt.save(doc, out, {}).has_value());
  const auto warnings = prompt.resolve(SplitChoice::split, doc);
  ASSERT_TRUE(warnings.has_value());
  EXPECT_TRUE(warnings->empty());
  EXPECT_FALSE(prompt.open());
  sk::test::expect_valid_gltf(out, input);
  EXPECT_EQ(file_json(out)["meshes"].size(), file_json(input)["meshes"].size() + 1);
  const sk::Document back = sk::load_document(out);
  const sk::Positions& want = doc.sculpt_positions(doc.find_sculpt("blink"));
  EXPECT_LT((back.sculpt_positions(back.find_sculpt("blink")) - want).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(UiSplitPrompt, InstancesEditedAlikeAreWrittenWithoutAsking) {
  const std::string dir = sk::test::make_temp_dir("ui-split-alike");
  const std::string input = sk::test::character_scene().write(dir + "/in.gltf");
  sk::Document doc = sk::load_document(input);
  sk::Positions blink = doc.sculpt_positions(doc.find_sculpt("blink"));
  for (const sk::GltfPartInfo& part : sk::gltf_parts(doc))
    if (part.node == "EyeL") blink.middleRows(part.first_vertex, part.vertex_count).col(1).array() += 0.02;
  doc.set_sculpt_positions(doc.find_sculpt("blink"), blink);
  SplitPrompt prompt;
  const std::string out = dir + "/out.gltf";
  const auto warnings = prompt.save(doc, out, {});
  ASSERT_TRUE(warnings.has_value());
  EXPECT_FALSE(prompt.open());
  sk::test::expect_valid_gltf(out, input);
  EXPECT_EQ(file_json(out)["meshes"].size(), file_json(input)["meshes"].size());
}

}  // namespace
