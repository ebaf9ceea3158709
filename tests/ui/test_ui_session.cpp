// DocumentSession: undo/redo of every edit, selection surviving sculpt switches, unsaved state.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>

#include "app/ui/document_session.h"
#include "core/io/io.h"
#include "core/mesh/primitives.h"
#include "core/tools/bandage/bandage.h"
#include "tests/support/test_support.h"

namespace {

using sk::ui::DocumentSession;

sk::Document grid_document(int sculpts) {
  sk::Mesh m = sk::make_quad_grid(4, 3);
  sk::Document doc;
  doc.topology = m.topology;
  doc.rest = m.positions;
  for (int k = 0; k < sculpts; ++k) {
    sk::Positions p = m.positions;
    p.col(2).array() += 0.5 * (k + 1);
    std::string name = "s";
    name += std::to_string(k);
    doc.add_sculpt(name, p);
  }
  return doc;
}

TEST(UiSession, SelectionSurvivesSwitchingSculpts) {
  DocumentSession s(grid_document(2));
  sk::VertexWeights w = sk::VertexWeights::Zero(s.num_vertices());
  w[3] = 1;
  w[7] = 0.25;
  s.set_selection(w, "Select");
  s.set_active_sculpt(1);
  s.set_active_sculpt(-1);
  s.set_active_sculpt(0);
  EXPECT_EQ(s.selection(), w);
}

TEST(UiSession, StrokeIsOneUndoStepAndRestoresBitForBit) {
  DocumentSession s(grid_document(1));
  const sk::VertexWeights before = s.selection();
  s.begin_stroke();
  for (int dab = 0; dab < 5; ++dab) s.selection_for_stroke()[dab] = 0.1 * (dab + 1);
  s.end_stroke();
  const sk::VertexWeights after = s.selection();
  EXPECT_EQ(s.history().size(), 1u);
  s.undo();
  EXPECT_EQ(s.selection(), before);
  s.redo();
  EXPECT_EQ(s.selection(), after);
}

TEST(UiSession, StrokeThatChangesNothingRecordsNothing) {
  DocumentSession s(grid_document(1));
  s.begin_stroke();
  s.selection_for_stroke()[0] = 0.0;  // already zero
  s.end_stroke();
  EXPECT_FALSE(s.history().can_undo());
  EXPECT_FALSE(s.modified());
}

TEST(UiSession, ShapeEditUndoRedoAndOnlyChangedRowsStored) {
  DocumentSession s(grid_document(2));
  const sk::Positions original = s.document().sculpt_positions(1);
  sk::Positions edited = original;
  edited.row(4) += Eigen::RowVector3d(1, 2, 3);
  ASSERT_EQ(s.set_sculpt_positions(1, edited, "Bandage"), "");
  EXPECT_EQ(s.document().sculpt_positions(1), edited);
  EXPECT_EQ(s.history().undo_label(), "Bandage");
  s.undo();
  EXPECT_EQ(s.document().sculpt_positions(1), original);
  EXPECT_EQ(s.document().sculpt_positions(0), grid_document(2).sculpt_positions(0));
  s.redo();
  EXPECT_EQ(s.document().sculpt_positions(1), edited);
}

// Undo and redo swap an edit's rows with the sculpt's: any number of them alternate between the
// two states, and two edits of one sculpt undo in order.
TEST(UiSession, RepeatedUndoRedoOfTwoEditsAlternatesExactly) {
  DocumentSession s(grid_document(2));
  const sk::Positions original = s.document().sculpt_positions(1);
  sk::Positions first = original, second;
  first.row(4) += Eigen::RowVector3d(1, 2, 3);
  second = first;
  second.row(4) -= Eigen::RowVector3d(0.5, 0, 0);
  second.row(7) += Eigen::RowVector3d(0, 0, 1);
  ASSERT_EQ(s.set_sculpt_positions(1, first, "first"), "");
  ASSERT_EQ(s.set_sculpt_positions(1, second, "second"), "");
  for (int round = 0; round < 3; ++round) {
    s.undo();
    EXPECT_EQ(s.document().sculpt_positions(1), first);
    s.undo();
    EXPECT_EQ(s.document().sculpt_positions(1), original);
    s.redo();
    EXPECT_EQ(s.document().sculpt_positions(1), first);
    s.redo();
    EXPECT_EQ(s.document().sculpt_positions(1), second);
  }
}

TEST(UiSession, ResetToRestIsUndoable) {
  DocumentSession s(grid_document(1));
  const sk::Positions sculpted = s.document().sculpt_positions(0);
  ASSERT_EQ(s.reset_sculpt_to_rest(0), "");
  EXPECT_EQ(s.document().sculpt_positions(0), s.document().rest);
  s.undo();
  EXPECT_EQ(s.document().sculpt_positions(0), sculpted);
}

TEST(UiSession, AddCopyDeleteRenameUndoRestoreTheList) {
  DocumentSession s(grid_document(2));
  const auto names = [&] {
    std::vector<std::string> n;
    for (const auto& sc : s.document().sculpts) n.push_back(sc.name);
    return n;
  };
  ASSERT_EQ(s.copy_sculpt(0), "");
  EXPECT_EQ(names(), (std::vector<std::string>{"s0", "s1", "s0_copy"}));
  EXPECT_EQ(s.active_sculpt(), 2);
  EXPECT_EQ(s.document().sculpt_positions(2), s.document().sculpt_positions(0));
  ASSERT_EQ(s.rename_sculpt(2, "smile"), "");
  EXPECT_NE(s.rename_sculpt(2, "s1"), "");  // duplicate refused
  EXPECT_NE(s.rename_sculpt(2, ""), "");
  ASSERT_EQ(s.delete_sculpt(0), "");
  EXPECT_EQ(names(), (std::vector<std::string>{"s1", "smile"}));
  s.undo();
  EXPECT_EQ(names(), (std::vector<std::string>{"s0", "s1", "smile"}));
  EXPECT_EQ(s.document().sculpt_positions(0), grid_document(2).sculpt_positions(0));
  s.undo();
  EXPECT_EQ(names(), (std::vector<std::string>{"s0", "s1", "s0_copy"}));
  s.undo();
  EXPECT_EQ(names(), (std::vector<std::string>{"s0", "s1"}));
  EXPECT_LE(s.active_sculpt(), 1);
  s.redo();
  s.redo();
  s.redo();
  EXPECT_EQ(names(), (std::vector<std::string>{"s1", "smile"}));
}

TEST(UiSession, AddedSculptsGetUniqueNamesAndWrongSizeIsRefused) {
  DocumentSession s(grid_document(1));
  sk::Positions p = s.document().rest;
  const sk::SculptShape at_rest(p, p);
  std::vector<sk::Sculpt> batch{{"s0", at_rest}, {"s0", at_rest}, {"new", at_rest}};
  ASSERT_EQ(s.add_sculpts(batch, "Transfer"), "");
  ASSERT_EQ(s.document().sculpts.size(), 4u);
  EXPECT_EQ(s.document().sculpts[1].name, "s0_2");
  EXPECT_EQ(s.document().sculpts[2].name, "s0_3");
  EXPECT_EQ(s.document().sculpts[3].name, "new");
  sk::Positions wrong(3, 3);
  EXPECT_NE(s.add_sculpt({"bad", sk::SculptShape(wrong, wrong)}), "");
  EXPECT_EQ(s.document().sculpts.size(), 4u);
  s.undo();  // the whole transfer batch is one step
  EXPECT_EQ(s.document().sculpts.size(), 1u);
}

TEST(UiSession, ModifiedFollowsSavedState) {
  DocumentSession s(grid_document(1));
  EXPECT_FALSE(s.modified());
  sk::VertexWeights w = sk::VertexWeights::Ones(s.num_vertices());
  s.set_selection(w, "All");
  EXPECT_TRUE(s.modified());
  s.mark_saved("/tmp/x.glb");
  EXPECT_FALSE(s.modified());
  s.undo();
  EXPECT_TRUE(s.modified());
  s.redo();
  EXPECT_FALSE(s.modified());  // back at the saved state
  s.undo();
  s.rename_sculpt(0, "other");  // new branch: the saved state is gone from the history
  EXPECT_TRUE(s.modified());
}

TEST(UiSession, PreviewWeightBlendsTowardsRest) {
  DocumentSession s(grid_document(1));
  s.set_preview_weight(0.5);
  const sk::Positions shown = s.display_positions();
  const sk::Positions expected =
      0.5 * (s.document().rest + s.document().sculpt_positions(0));
  EXPECT_LT((shown - expected).cwiseAbs().maxCoeff(), 1e-12);
  s.set_active_sculpt(-1);
  EXPECT_EQ(s.display_positions(), s.document().rest);
}

TEST(UiSession, UndoBudgetDropsOldestButKeepsNewest) {
  sk::ui::UndoStack stack(100);
  int value = 0;
  for (int k = 1; k <= 5; ++k) {
    value = k;
    stack.push({"set", [&value, k] { value = k - 1; }, [&value, k] { value = k; }, 40});
  }
  EXPECT_EQ(stack.size(), 2u);  // 2 × 40 ≤ 100 < 3 × 40
  stack.undo();
  stack.undo();
  EXPECT_EQ(value, 3);
  EXPECT_FALSE(stack.can_undo());
}

// A 300-shape rig, each shape moving a contiguous band of a grid (as facial shapes move a region).
sk::Document rig_of_300_shapes() {
  const sk::Mesh m = sk::make_quad_grid(40, 40, 0.1);
  sk::Document doc;
  doc.topology = m.topology;
  doc.rest = m.positions;
  const int n = doc.num_vertices();
  for (int k = 0; k < 300; ++k) {
    sk::Positions p = m.positions;
    const int first = (k * 37) % n, count = n / 20 + (k * 13) % (n / 5);
    for (int v = first; v < std::min(n, first + count); ++v)
      p(v, 2) += 0.01 * (1 + k % 7) * std::sin(0.05 * v + k);
    doc.add_sculpt("shape" + std::to_string(k), p);
  }
  return doc;
}

bool same_bits(const sk::Positions& a, const sk::Positions& b) {
  return a.rows() == b.rows() && std::memcmp(a.data(), b.data(), static_cast<size_t>(a.size()) * sizeof(double)) == 0;
}

TEST(UiSession, A300ShapeRigOpensEditsUndoesSavesAndReopens) {
  const std::string dir = sk::test::make_temp_dir("ui-session-300");
  sk::save_document(rig_of_300_shapes(), dir + "/rig.glb");
  const sk::Document opened = sk::load_document(dir + "/rig.glb");
  ASSERT_EQ(opened.sculpts.size(), 300u);
  std::size_t kept = 0;
  for (const sk::Sculpt& s : opened.sculpts) kept += s.shape.bytes();
  EXPECT_LT(kept, 300 * static_cast<std::size_t>(opened.rest.size()) * sizeof(double) / 3);  // moved rows only

  DocumentSession s(opened);
  const int edited = 150;
  s.set_active_sculpt(edited);
  sk::VertexWeights selection = sk::VertexWeights::Zero(s.num_vertices());
  for (int v = 200; v < 400; ++v) selection[v] = 1;
  const sk::Positions before = s.active_positions();
  const sk::Positions bandaged = sk::BandageSolver(opened.topology, opened.rest).solve(before, selection);
  ASSERT_FALSE(same_bits(bandaged, before));
  ASSERT_EQ(s.set_sculpt_positions(edited, bandaged, "Bandage"), "");
  EXPECT_TRUE(same_bits(s.document().sculpt_positions(edited), bandaged));
  EXPECT_TRUE(same_bits(s.active_positions(), bandaged));
  s.undo();
  EXPECT_TRUE(same_bits(s.document().sculpt_positions(edited), before));
  EXPECT_TRUE(same_bits(s.active_positions(), before));
  s.redo();
  EXPECT_TRUE(same_bits(s.document().sculpt_positions(edited), bandaged));

  sk::save_document(s.document(), dir + "/edited.glb");
  const sk::Document back = sk::load_document(dir + "/edited.glb");
  ASSERT_EQ(back.sculpts.size(), 300u);
  EXPECT_TRUE(same_bits(back.rest, opened.rest));
  for (int k = 0; k < 300; ++k) {
    ASSERT_EQ(back.sculpts[k].name, opened.sculpts[k].name);
    if (k != edited) {
      EXPECT_TRUE(same_bits(back.sculpt_positions(k), opened.sculpt_positions(k))) << k;  // written back bit for bit
      EXPECT_EQ(back.sculpts[k].shape.moved_rows(), opened.sculpts[k].shape.moved_rows()) << k;
    }
  }
  EXPECT_LT((back.sculpt_positions(edited) - bandaged).cwiseAbs().maxCoeff(), 1e-6);  // float deltas in the file
}

}  // namespace
