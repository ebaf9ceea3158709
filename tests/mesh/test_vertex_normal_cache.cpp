// VertexNormalCache against a full vertex_normals() of the same shape: bit for bit after local
// edits (a brush-like patch, a single vertex, a boundary vertex), no change, and a large edit.
#include <gtest/gtest.h>

#include <random>

#include "core/mesh/primitives.h"
#include "core/mesh/vertex_normal_cache.h"

namespace {

void expect_bitwise_equal(const sk::Positions& got, const sk::Positions& expected) {
  ASSERT_EQ(got.rows(), expected.rows());
  for (Eigen::Index v = 0; v < got.rows(); ++v)
    ASSERT_EQ(got.row(v), expected.row(v)) << "vertex " << v;
}

TEST(VertexNormalCache, LocalEditsGiveTheFullRecomputationBitForBit) {
  const sk::Mesh grid = sk::make_quad_grid(40, 30, 0.1);
  const sk::Topology& t = *grid.topology;
  sk::Positions x = grid.positions;
  sk::VertexNormalCache cache;
  expect_bitwise_equal(cache.update(t, x), sk::vertex_normals(t, x));

  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.05);
  // A patch around an interior vertex, one vertex, then a corner (boundary) vertex.
  for (const int centre : {15 * 41 + 20, 7 * 41 + 3, 0}) {
    const Eigen::RowVector3d c = x.row(centre);
    for (Eigen::Index v = 0; v < x.rows(); ++v)
      if ((x.row(v) - c).norm() < (centre == 7 * 41 + 3 ? 1e-9 : 0.35))
        x.row(v) += Eigen::RowVector3d(noise(rng), noise(rng), noise(rng));
    expect_bitwise_equal(cache.update(t, x), sk::vertex_normals(t, x));
  }
  expect_bitwise_equal(cache.update(t, x), sk::vertex_normals(t, x));  // nothing changed
}

TEST(VertexNormalCache, LargeEditsAndNewShapesRecomputeEverything) {
  const sk::Mesh sphere = sk::make_quad_sphere(12);
  const sk::Topology& t = *sphere.topology;
  sk::VertexNormalCache cache;
  cache.update(t, sphere.positions);
  const sk::Positions squashed = sphere.positions * Eigen::Vector3d(1, 0.5, 2).asDiagonal();
  expect_bitwise_equal(cache.update(t, squashed), sk::vertex_normals(t, squashed));

  const sk::Mesh grid = sk::make_quad_grid(5, 4);  // another vertex count
  expect_bitwise_equal(cache.update(*grid.topology, grid.positions),
                       sk::vertex_normals(*grid.topology, grid.positions));
}

}  // namespace
