// SculptShape: a sculpt stored as the rows that differ from the rest, bit for bit.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "core/base/error.h"
#include "core/mesh/document.h"
#include "core/mesh/primitives.h"
#include "core/mesh/sculpt_shape.h"

namespace sk {
namespace {

bool same_bits(const Positions& a, const Positions& b) {
  return a.rows() == b.rows() && std::memcmp(a.data(), b.data(), static_cast<size_t>(a.size()) * sizeof(double)) == 0;
}

Positions grid_rest() { return make_quad_grid(20, 20).positions; }  // 441 vertices

TEST(SculptShape, DenseToSparseToDenseKeepsEveryBit) {
  Positions rest = grid_rest();
  rest(0, 0) = 0.0;
  rest(1, 1) = -0.0;
  rest(2, 2) = std::numeric_limits<double>::denorm_min();
  Positions full = rest;
  full(0, 0) = -0.0;                                        // equal in value, not in bits
  full(1, 1) = 0.0;
  full(2, 2) = 2 * std::numeric_limits<double>::denorm_min();  // a denormal step
  full(3, 0) = std::nextafter(rest(3, 0), 1e9);            // one ulp
  full(4, 1) = std::numeric_limits<double>::quiet_NaN();
  full(5, 2) += 0.25;
  const SculptShape shape(rest, full);
  EXPECT_TRUE(same_bits(shape.positions(rest), full));
  EXPECT_EQ(shape.moved_rows(), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(shape.vertex_count(), rest.rows());
}

TEST(SculptShape, TheRestItselfMovesNoRow) {
  const Positions rest = grid_rest();
  const SculptShape shape(rest, rest);
  EXPECT_TRUE(shape.moved_rows().empty());
  EXPECT_TRUE(same_bits(shape.positions(rest), rest));
}

TEST(SculptShape, MemoryIsProportionalToTheMovedRows) {
  const Positions rest = grid_rest();
  Positions full = rest;
  for (int v = 0; v < 40; ++v) full(v * 11, 2) += 1.0;
  const SculptShape shape(rest, full);
  ASSERT_EQ(shape.moved_rows().size(), 40u);
  EXPECT_EQ(shape.bytes(), 40 * (sizeof(int) + 3 * sizeof(double)));
  EXPECT_LT(shape.bytes(), static_cast<size_t>(rest.size()) * sizeof(double) / 5);  // 40 of 441 rows move
}

TEST(SculptShape, SetRowsMergesEditsAndDropsRowsBackAtRest) {
  const Positions rest = grid_rest();
  Positions full = rest;
  full.row(3) += Eigen::RowVector3d(1, 0, 0);
  full.row(7) += Eigen::RowVector3d(0, 1, 0);
  SculptShape shape(rest, full);
  // Row 3 back to rest, row 5 moved, row 9 moved: only 5, 7 and 9 remain stored.
  Positions values(3, 3);
  values.row(0) = rest.row(3);
  values.row(1) = rest.row(5) + Eigen::RowVector3d(0, 0, 2);
  values.row(2) = rest.row(9) - Eigen::RowVector3d(0, 0, 2);
  const std::vector<int> rows{3, 5, 9};
  shape.set_rows(rest, rows, values);
  for (size_t k = 0; k < rows.size(); ++k) full.row(rows[k]) = values.row(static_cast<Eigen::Index>(k));
  EXPECT_EQ(shape.moved_rows(), (std::vector<int>{5, 7, 9}));
  EXPECT_TRUE(same_bits(shape.positions(rest), full));
}

TEST(SculptShape, ARebaseKeepsTheShape) {
  const Positions rest = grid_rest();
  Positions full = rest;
  full.row(2) += Eigen::RowVector3d(0.5, 0, 0);
  SculptShape shape(rest, full);
  Positions new_rest = rest;
  new_rest.row(10) += Eigen::RowVector3d(0, 0.5, 0);  // the sculpt stays where the old rest was
  new_rest.row(2) = full.row(2);                       // the rest reaches the sculpt: no longer moved
  shape.rebase(rest, new_rest);
  EXPECT_EQ(shape.moved_rows(), (std::vector<int>{10}));
  EXPECT_TRUE(same_bits(shape.positions(new_rest), full));
}

TEST(SculptShape, ARestOfAnotherSizeIsRefused) {
  const Positions rest = grid_rest();
  const SculptShape shape(rest, rest);
  EXPECT_THROW(shape.positions(rest.topRows(10)), Error);
  EXPECT_THROW(SculptShape(rest, rest.topRows(10)), Error);
}

TEST(SculptShape, TheDocumentSetsRestKeepingItsSculpts) {
  Document doc;
  doc.rest = grid_rest();
  Positions full = doc.rest;
  full.row(4) *= 2.0;
  doc.add_sculpt("double", full);
  Positions moved_rest = doc.rest;
  moved_rest.col(2).array() += 1.0;
  doc.set_rest(moved_rest);
  EXPECT_TRUE(same_bits(doc.sculpt_positions(0), full));
  EXPECT_TRUE(same_bits(doc.rest, moved_rest));
}

}  // namespace
}  // namespace sk
