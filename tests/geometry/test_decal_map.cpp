#include "core/geometry/decal_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/mesh/primitives.h"

namespace sk {
namespace {

// A 2×2-quad grid whose columns sit at x = −a, 0, b and rows at y = −c, 0, d; vertex 4 is the
// centre with spans a (−x), b (+x), c (−y), d (+y).
Mesh uneven_stencil(double a, double b, double c, double d) {
  Mesh m = make_quad_grid(2, 2);
  const double xs[3] = {-a, 0, b}, ys[3] = {-c, 0, d};
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) m.positions.row(3 * j + i) << xs[i], ys[j], 0.0;
  return m;
}

double weight_towards(const Mesh& m, const std::vector<double>& w, int v,
                      const Eigen::Vector3d& direction) {
  const auto ring = m.topology->ring(v);
  for (size_t k = 0; k < ring.size(); ++k) {
    const Eigen::Vector3d e = (m.positions.row(ring[k]) - m.positions.row(v)).transpose();
    if (e.normalized().dot(direction) > 0.999) return w[k];
  }
  ADD_FAILURE() << "no spoke towards " << direction.transpose();
  return -1;
}

TEST(DecalMap, KeepsEdgeLengthsAndRescalesAnglesToFullTurn) {
  // A cone apex: its 1-ring angles sum to less than 2π in 3-D.
  Mesh m = make_quad_grid(2, 2);
  m.positions(4, 2) = 0.7;
  const DecalMap map = decal_map(*m.topology, m.positions, 4);
  ASSERT_FALSE(map.degenerate);
  const auto ring = m.topology->ring(4);
  ASSERT_EQ(map.spokes.size(), 4u);
  double turn = 0.0;
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(map.spokes[k].norm(), (m.positions.row(ring[k]) - m.positions.row(4)).norm(), 1e-15);
    const Eigen::Vector2d a = map.spokes[k], b = map.spokes[(k + 1) % 4];
    const double gap = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    EXPECT_NEAR(gap, std::numbers::pi / 2, 1e-12);  // symmetric cone: equal gaps
    turn += gap;
  }
  EXPECT_NEAR(turn, 2 * std::numbers::pi, 1e-12);
  EXPECT_NEAR(map.spokes[0].y(), 0.0, 1e-15);
}

TEST(DecalMap, BoundaryRingOpensToHalfTurn) {
  Mesh m = make_quad_grid(2, 2);
  m.positions(1, 2) = 0.3;  // bottom edge midpoint, bent out of plane
  const DecalMap map = decal_map(*m.topology, m.positions, 1);
  ASSERT_EQ(map.spokes.size(), 3u);
  const double first = std::atan2(map.spokes[0].y(), map.spokes[0].x());
  const double last = std::atan2(map.spokes[2].y(), map.spokes[2].x());
  EXPECT_NEAR(first, 0.0, 1e-15);
  EXPECT_NEAR(last, std::numbers::pi, 1e-12);
}

TEST(SpanAwareWeights, RegularGridGivesQuarters) {
  Mesh m = make_quad_grid(4, 4, 0.37);
  for (int v : {6, 7, 12, 18}) {
    bool fallback = true;
    const auto w = span_aware_weights(decal_map(*m.topology, m.positions, v), &fallback);
    EXPECT_FALSE(fallback);
    ASSERT_EQ(w.size(), 4u);
    for (double wk : w) EXPECT_NEAR(wk, 0.25, 1e-15);
  }
}

TEST(SpanAwareWeights, UnevenQuadStencilMatchesClosedForm) {
  const double a = 0.5, b = 1.7, c = 2.3, d = 0.4;
  Mesh m = uneven_stencil(a, b, c, d);
  const auto w = span_aware_weights(decal_map(*m.topology, m.positions, 4));
  EXPECT_NEAR(weight_towards(m, w, 4, -Eigen::Vector3d::UnitX()), b / (2 * (a + b)), 1e-15);
  EXPECT_NEAR(weight_towards(m, w, 4, Eigen::Vector3d::UnitX()), a / (2 * (a + b)), 1e-15);
  EXPECT_NEAR(weight_towards(m, w, 4, -Eigen::Vector3d::UnitY()), d / (2 * (c + d)), 1e-15);
  EXPECT_NEAR(weight_towards(m, w, 4, Eigen::Vector3d::UnitY()), c / (2 * (c + d)), 1e-15);
  // Hence the modelled layout is a fixed point: Σ w (x_j − x_i) = 0.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const auto ring = m.topology->ring(4);
  for (size_t k = 0; k < 4; ++k) sum += w[k] * (m.positions.row(ring[k]) - m.positions.row(4)).transpose();
  EXPECT_LT(sum.norm(), 1e-15);
  // Uniform weights do not have that property here.
  Eigen::Vector3d uniform = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < 4; ++k) uniform += 0.25 * (m.positions.row(ring[k]) - m.positions.row(4)).transpose();
  EXPECT_GT(uniform.norm(), 0.1);
}

TEST(SpanAwareWeights, BoundaryVertexSlidesAlongTheBoundaryOnly) {
  Mesh m = make_quad_grid(2, 2);
  const auto w = span_aware_weights(decal_map(*m.topology, m.positions, 1));
  EXPECT_NEAR(weight_towards(m, w, 1, Eigen::Vector3d::UnitX()), 0.5, 1e-15);
  EXPECT_NEAR(weight_towards(m, w, 1, -Eigen::Vector3d::UnitX()), 0.5, 1e-15);
  EXPECT_NEAR(weight_towards(m, w, 1, Eigen::Vector3d::UnitY()), 0.0, 1e-15);
}

TEST(SpanAwareWeights, ZeroLengthEdgeFallsBackToUniform) {
  Mesh m = make_quad_grid(2, 2);
  m.positions.row(5) = m.positions.row(4);
  const DecalMap map = decal_map(*m.topology, m.positions, 4);
  EXPECT_TRUE(map.degenerate);
  bool fallback = false;
  const auto w = span_aware_weights(map, &fallback);
  EXPECT_TRUE(fallback);
  for (double wk : w) EXPECT_EQ(wk, 0.25);
}

TEST(SpanAwareWeights, CollinearNeighboursFallBackToUniform) {
  // All four neighbours on the x axis: the perpendicular spread vanishes for every spoke.
  Mesh m = make_quad_grid(2, 2);
  const auto ring = m.topology->ring(4);
  const double xs[4] = {1.0, 0.5, -1.0, -0.7};
  for (int k = 0; k < 4; ++k) m.positions.row(ring[k]) << xs[k], 0.0, 0.0;
  m.positions.row(4).setZero();
  bool fallback = false;
  const auto w = span_aware_weights(decal_map(*m.topology, m.positions, 4), &fallback);
  EXPECT_TRUE(fallback);
  for (double wk : w) EXPECT_EQ(wk, 0.25);
}

TEST(SpanAwareWeights, CollapsedRingAndNonFiniteInputFallBack) {
  Mesh m = make_quad_grid(2, 2);
  for (int v : m.topology->ring(4)) m.positions.row(v) = m.positions.row(4);
  EXPECT_TRUE(decal_map(*m.topology, m.positions, 4).degenerate);
  m = make_quad_grid(2, 2);
  m.positions(5, 0) = std::nan("");
  const DecalMap map = decal_map(*m.topology, m.positions, 4);
  EXPECT_TRUE(map.degenerate);
  for (const auto& u : map.spokes) EXPECT_TRUE(u.allFinite());
  for (double wk : span_aware_weights(map)) EXPECT_EQ(wk, 0.25);
}

}  // namespace
}  // namespace sk
