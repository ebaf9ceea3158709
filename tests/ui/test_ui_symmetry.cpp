// SymmetryActions: the Sculpts panel's flip / mirror / split / combine give the CLI's sculpts, bit
// for bit, each as one undo entry.
#include <gtest/gtest.h>

#include "app/ui/symmetry_actions.h"
#include "core/io/io.h"
#include "tests/support/test_support.h"
#include "tests/tools/symmetry/symmetry_test_data.h"

namespace sk {
namespace {

using test::quoted;

Positions named(const ui::DocumentSession& s, const std::string& name) {
  const int i = s.document().find_sculpt(name);
  EXPECT_GE(i, 0) << name;
  return s.document().sculpt_positions(static_cast<size_t>(std::max(i, 0)));
}

bool same_bits(const Positions& a, const Positions& b) { return (a.array() == b.array()).all(); }

TEST(UiSymmetry, FlipAndSplitGiveTheClisSculpts) {
  const std::string dir = test::make_temp_dir("ui-symmetry");
  const std::string rest = quoted(test::ict_file("generic_neutral_mesh"));
  const std::string smile = quoted(test::ict_file("mouthSmile_L"));
  auto r = test::run_cli("symmetry flip --mesh " + rest + " --sculpt " + smile + " -o " + quoted(dir + "/flip.obj"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run_cli("symmetry split --mesh " + rest + " --sculpt " + smile + " --width 1.5 -o " +
                    quoted(dir + "/split.obj"));
  ASSERT_EQ(r.exit_code, 0) << r.err;

  ui::DocumentSession session(test::ict_document({"mouthSmile_L"}));
  ui::SymmetryActions actions;
  EXPECT_NE(actions.map_summary(session).find("100.00% matched by topology"), std::string::npos);
  ASSERT_EQ(actions.flip(session, 0), "");
  EXPECT_TRUE(same_bits(named(session, "mouthSmile_R"), load_document(dir + "/flip.obj").rest));
  ASSERT_EQ(actions.split(session, 0, 1.5), "");
  EXPECT_TRUE(same_bits(named(session, "mouthSmile_L_L"), load_document(dir + "/split_L.obj").rest));
  EXPECT_TRUE(same_bits(named(session, "mouthSmile_L_R"), load_document(dir + "/split_R.obj").rest));
  ASSERT_EQ(session.document().sculpts.size(), 4u);

  // One undo entry per action: split goes first, then flip, and redo brings both back.
  EXPECT_EQ(session.history().undo_label(), "Split mouthSmile_L");
  session.undo();
  EXPECT_EQ(session.document().sculpts.size(), 2u);
  EXPECT_EQ(session.history().undo_label(), "Flip mouthSmile_L");
  session.undo();
  EXPECT_EQ(session.document().sculpts.size(), 1u);
  session.redo();
  session.redo();
  EXPECT_TRUE(same_bits(named(session, "mouthSmile_L_R"), load_document(dir + "/split_R.obj").rest));
}

TEST(UiSymmetry, FlipReplacesTheOtherSideAndMirrorAndCombineAreUndoable) {
  ui::DocumentSession session(test::ict_document({"eyeBlink_L", "eyeBlink_R"}));
  const Positions artist_right = named(session, "eyeBlink_R");
  ui::SymmetryActions actions;
  ASSERT_EQ(actions.flip(session, 0), "");
  EXPECT_EQ(session.document().sculpts.size(), 2u);  // replaced, not added
  EXPECT_FALSE(same_bits(named(session, "eyeBlink_R"), artist_right));
  session.undo();
  EXPECT_TRUE(same_bits(named(session, "eyeBlink_R"), artist_right));

  const Document& doc = session.document();
  const SymmetryOps ops(*doc.topology, doc.rest, compute_symmetry_map(*doc.topology, doc.rest, {}), {}, "ict");
  const Positions expected = ops.mirror(named(session, "eyeBlink_L"), MirrorSide::negative);
  ASSERT_EQ(actions.mirror(session, 0, MirrorSide::negative), "");
  EXPECT_TRUE(same_bits(named(session, "eyeBlink_L"), expected));
  EXPECT_EQ(session.history().undo_label(), "Mirror eyeBlink_L");

  ASSERT_EQ(actions.combine(session, {0, 1}, "eyeBlink"), "");
  const Positions first = doc.sculpt_positions(0), second = doc.sculpt_positions(1);
  const Positions sum = combine_sculpts(doc.rest, {&first, &second});
  EXPECT_TRUE(same_bits(named(session, "eyeBlink"), sum));
  EXPECT_EQ(actions.flip(session, 7), "no sculpt is active");
}

TEST(UiSymmetry, NonSymmetricMeshGivesTheMessageAndNoEdit) {
  Document doc = test::ict_document({"mouthSmile_L"});
  std::vector<std::vector<int>> faces;
  for (int f = 0; f < doc.topology->num_faces(); ++f) {
    const auto v = doc.topology->face(f);
    if (v.size() == 4 && doc.rest(v[0], 0) > 3 && doc.rest(v[0], 0) < 6 && std::abs(doc.rest(v[0], 1) + 1) < 3) {
      faces.push_back({v[0], v[1], v[2]});
      faces.push_back({v[0], v[2], v[3]});
    } else {
      faces.emplace_back(v.begin(), v.end());
    }
  }
  doc.topology = std::make_shared<Topology>(doc.num_vertices(), faces);
  ui::DocumentSession session(std::move(doc));
  ui::SymmetryActions actions;
  const std::string message = actions.split(session, 0, 1.0);
  EXPECT_NE(message.find("is not mirror-symmetric by topology"), std::string::npos) << message;
  EXPECT_NE(message.find("% of the vertices matched"), std::string::npos) << message;
  EXPECT_EQ(session.document().sculpts.size(), 1u);
  EXPECT_FALSE(session.history().can_undo());
}

}  // namespace
}  // namespace sk
