// core/io/usd_bridge: documents through the pxr helper process and back, the payload's exactness,
// and its failures as one sk::Error line. (The stage-level behaviour is tested with pxr itself in
// tests/python/test_usd*.py.)
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "core/base/atomic_file.h"
#include "core/base/error.h"
#include "core/io/io.h"
#include "core/io/usd_bridge.h"
#include "core/samples/procedural_arm.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

TEST(UsdBridge, UsdExtensionsOnly) {
  for (const char* path : {"a.usd", "b.USDA", "c.usdc", "d.usdz"}) EXPECT_TRUE(is_usd_path(path)) << path;
  for (const char* path : {"a.glb", "b.gltf", "c.obj", "usd", "d.usd.bak"}) EXPECT_FALSE(is_usd_path(path)) << path;
}

// A new stage from a generated document reads back with the same topology, rest and sculpts:
// float32 values in, the same doubles out.
TEST(UsdBridge, NewStageRoundTripsExactly) {
  const std::string dir = test::make_temp_dir("usd_bridge_round_trip");
  const Document arm = load_document(test::source_dir() + "/assets/sample_arm.glb");
  const std::string path = dir + "/arm.usdc";
  save_document(arm, path);
  const Document back = load_document(path);
  EXPECT_EQ(back.format, FileFormat::usd);
  ASSERT_TRUE(back.topology->same_connectivity(*arm.topology));
  EXPECT_EQ(back.rest, arm.rest);
  ASSERT_EQ(back.sculpts.size(), arm.sculpts.size());
  for (size_t s = 0; s < arm.sculpts.size(); ++s) {
    EXPECT_EQ(back.sculpts[s].name, arm.sculpts[s].name);
    EXPECT_EQ(Positions(back.sculpt_positions(s) - back.rest), Positions(arm.sculpt_positions(s) - arm.rest));
  }
  ASSERT_EQ(usd_parts(back).size(), 1u);
  EXPECT_EQ(usd_parts(back)[0].vertex_count, arm.num_vertices());
  EXPECT_TRUE(usd_notes(back).empty());
}

// An edit written back and read again: the edited vertex moved by the edit (float32), the others
// and the other sculpts exactly as they were.
TEST(UsdBridge, EditWritesOnlyTheChange) {
  const std::string dir = test::make_temp_dir("usd_bridge_edit");
  const std::string path = dir + "/arm.usda";
  save_document(load_document(test::source_dir() + "/assets/sample_arm.glb"), path);
  Document doc = load_document(path);
  const Document before = doc;
  test::edit_sculpt(doc, 1, [&](Positions& p) { p(7, 2) += 0.25; });
  const std::string out = dir + "/edited.usdc";
  save_document(doc, out);
  const Document back = load_document(out);
  EXPECT_EQ(back.rest, before.rest);
  EXPECT_EQ(back.sculpt_positions(0), before.sculpt_positions(0));
  EXPECT_NEAR(back.sculpt_positions(1)(7, 2), before.sculpt_positions(1)(7, 2) + 0.25, 1e-6);
  Positions others = back.sculpt_positions(1);
  others.row(7) = before.sculpt_positions(1).row(7);
  EXPECT_EQ(others, before.sculpt_positions(1));
  EXPECT_THROW(save_document(doc, path), Error);  // never the input
}

TEST(UsdBridge, FailuresAreOneLineNamingTheFile) {
  const std::string dir = test::make_temp_dir("usd_bridge_errors");
  const std::string missing = dir + "/missing.usda";
  try {
    load_document(missing);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": no such file");
  }
  const std::string garbage = test::write_file(dir + "/garbage.usdc", "not a crate file");
  try {
    load_document(garbage);
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(garbage + ": cannot open the stage: ", 0), 0u) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  EXPECT_EQ(test::folder_listing(dir), (std::set<std::string>{"garbage.usdc"}));
}

}  // namespace
}  // namespace sk
