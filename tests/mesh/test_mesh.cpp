#include <gtest/gtest.h>

#include "core/base/error.h"
#include "core/mesh/mesh.h"
#include "core/mesh/primitives.h"

namespace sk {
namespace {

TEST(Topology, GridCountsAndBoundary) {
  Mesh grid = make_quad_grid(4, 3);
  const Topology& t = *grid.topology;
  EXPECT_EQ(t.num_vertices(), 20);
  EXPECT_EQ(t.num_faces(), 12);
  EXPECT_EQ(t.num_quads(), 12);
  EXPECT_EQ(t.num_triangles(), 0);
  EXPECT_EQ(t.edges().size(), 4u * 4 + 5u * 3);
  EXPECT_EQ(t.num_components(), 1);
  EXPECT_EQ(t.num_boundary_loops(), 1);
  EXPECT_TRUE(t.is_boundary_vertex(0));
  EXPECT_FALSE(t.is_boundary_vertex(6));
  EXPECT_TRUE(t.non_manifold_faces().empty());
}

// Consecutive ring spokes turn counter-clockwise around the face normal (+z for the grid), and a
// boundary ring runs from one boundary neighbour to the other through the faces.
TEST(Topology, RingsAreCounterClockwise) {
  Mesh grid = make_quad_grid(4, 4);
  const Topology& t = *grid.topology;
  for (int v = 0; v < t.num_vertices(); ++v) {
    auto ring = t.ring(v);
    const bool boundary = t.is_boundary_vertex(v);
    ASSERT_EQ(ring.size(), static_cast<size_t>(boundary ? (v == 0 || v == 4 || v == 20 || v == 24 ? 2 : 3) : 4));
    for (size_t k = 0; k + 1 < ring.size() + (boundary ? 0 : 1); ++k) {
      Eigen::Vector3d a = (grid.positions.row(ring[k]) - grid.positions.row(v)).transpose();
      Eigen::Vector3d b =
          (grid.positions.row(ring[(k + 1) % ring.size()]) - grid.positions.row(v)).transpose();
      EXPECT_GT(a.cross(b).z(), 0) << "vertex " << v << " spoke " << k;
    }
  }
}

TEST(Topology, SphereIsClosedAndOutward) {
  Mesh sphere = make_quad_sphere(5);
  const Topology& t = *sphere.topology;
  EXPECT_EQ(t.num_vertices(), 6 * 25 + 2);
  EXPECT_EQ(t.num_faces(), 150);
  EXPECT_EQ(t.num_boundary_loops(), 0);
  EXPECT_TRUE(t.non_manifold_faces().empty());
  for (int f = 0; f < t.num_faces(); ++f) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int v : t.face(f)) centre += sphere.positions.row(v).transpose();
    EXPECT_GT(face_vector_area(t, sphere.positions, f).dot(centre), 0);
  }
}

TEST(Topology, ComponentsAndNonManifoldFaces) {
  // Two separate triangles plus a third face on an edge already shared by two faces.
  std::vector<std::vector<int>> faces = {{0, 1, 2}, {1, 3, 2}, {3, 4, 5}, {1, 2, 6}};
  Topology t(8, faces);
  EXPECT_EQ(t.num_components(), 2);  // {0..6} and isolated vertex 7
  EXPECT_EQ(t.num_isolated_vertices(), 1);
  ASSERT_EQ(t.non_manifold_faces().size(), 1u);
  EXPECT_EQ(t.non_manifold_faces()[0], 3);
}

TEST(Topology, RejectsOutOfRangeIndexNamingTheSource) {
  try {
    Topology t(3, {{0, 1, 5}}, "bad.obj");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where(), "bad.obj");
    EXPECT_NE(std::string(e.what()).find("vertex 5"), std::string::npos);
  }
}

TEST(Geometry, FaceEdgeVectorsAndArea) {
  Mesh grid = make_quad_grid(1, 1, 2.0);
  Eigen::Matrix3Xd d = face_edge_vectors(*grid.topology, grid.positions, 0);
  EXPECT_EQ(d.cols(), 4);
  EXPECT_NEAR(d.rowwise().sum().norm(), 0.0, 1e-15);  // closed polygon
  EXPECT_NEAR(face_vector_area(*grid.topology, grid.positions, 0).z(), 4.0, 1e-15);
}

}  // namespace
}  // namespace sk
