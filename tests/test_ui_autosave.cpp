// Recovery file round trip, corruption handling and the autosave clock.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "atomic_file.h"
#include "autosave.h"
#include "error.h"
#include "primitives.h"
#include "test_support.h"

namespace {

sk::Document sphere_document() {
  sk::Mesh m = sk::make_quad_sphere(4);
  sk::Document d;
  d.path = "/somewhere/character.glb";
  d.topology = m.topology;
  d.rest = m.positions;
  sk::Positions p = m.positions * 1.1;
  d.sculpts.push_back({"inflate", p});
  d.sculpts.push_back({"flat", m.positions.array() * 0.5});
  return d;
}

TEST(UiAutosave, RecoveryRoundTripIsExact) {
  const std::string dir = sk::test::make_temp_dir("ui_autosave_roundtrip");
  const std::string path = dir + "/recovery.skr";
  sk::Document doc = sphere_document();
  sk::VertexWeights sel = sk::VertexWeights::Zero(doc.num_vertices());
  sel[5] = 0.75;
  sel[9] = 1.0;
  sk::ui::write_recovery_file(path, doc, sel, 1);
  sk::ui::RecoveredSession r = sk::ui::read_recovery_file(path);
  EXPECT_EQ(r.document.path, doc.path);
  EXPECT_TRUE(r.document.topology->same_connectivity(*doc.topology));
  EXPECT_EQ(r.document.rest, doc.rest);
  ASSERT_EQ(r.document.sculpts.size(), 2u);
  EXPECT_EQ(r.document.sculpts[1].name, "flat");
  EXPECT_EQ(r.document.sculpts[1].positions, doc.sculpts[1].positions);
  EXPECT_EQ(r.selection, sel);
  EXPECT_EQ(r.active_sculpt, 1);
}

TEST(UiAutosave, TruncatedOrForeignFileIsAClearError) {
  const std::string dir = sk::test::make_temp_dir("ui_autosave_corrupt");
  const std::string path = dir + "/recovery.skr";
  sk::Document doc = sphere_document();
  sk::ui::write_recovery_file(path, doc, sk::VertexWeights(), -1);
  const std::string bytes = sk::read_file_bytes(path);
  for (std::size_t cut : {bytes.size() - 1, bytes.size() / 2, std::size_t(30)}) {
    sk::write_file_atomic(path, bytes.substr(0, cut));
    try {
      sk::ui::read_recovery_file(path);
      ADD_FAILURE() << "truncated at " << cut << " was accepted";
    } catch (const sk::Error& e) {
      EXPECT_EQ(e.where(), path);
    }
  }
  sk::write_file_atomic(path, "v 0 0 0\n");
  EXPECT_THROW(sk::ui::read_recovery_file(path), sk::Error);
  EXPECT_THROW(sk::ui::read_recovery_file(dir + "/none.skr"), sk::Error);
}

TEST(UiAutosave, ClockFiresOncePerIntervalAndOnlyWhenChanged) {
  sk::ui::AutosaveClock clock(60.0);
  clock.mark_clean(0.0, 7);
  EXPECT_FALSE(clock.due(120.0, 7));  // unchanged since load
  EXPECT_FALSE(clock.due(30.0, 8));   // changed but interval not over
  EXPECT_TRUE(clock.due(61.0, 8));
  clock.mark_written(61.0, 8);
  EXPECT_FALSE(clock.due(200.0, 8));
  EXPECT_FALSE(clock.due(100.0, 9));
  EXPECT_TRUE(clock.due(121.0, 9));
}

}  // namespace
