#include "tests/support/baselines/subdivide.h"

#include <gtest/gtest.h>

#include "core/base/error.h"
#include "core/mesh/primitives.h"
#include "tests/support/test_meshes.h"

namespace sk {
namespace {

TEST(Subdivide, CountsAndClosedSurfaceEuler) {
  const Mesh sphere = make_quad_sphere(5);
  const Topology& t = *sphere.topology;
  const Subdivision s = subdivide_polygons(t);
  const Topology& u = *s.topology;
  EXPECT_EQ(u.num_vertices(), t.num_vertices() + int(t.edges().size()) + t.num_faces());
  EXPECT_EQ(u.num_faces(), int(t.face_vertices().size()));
  EXPECT_EQ(u.num_quads(), u.num_faces());
  EXPECT_EQ(u.num_vertices() - int(u.edges().size()) + u.num_faces(), 2);  // still a sphere
  EXPECT_TRUE(u.non_manifold_faces().empty());
  EXPECT_EQ(u.num_boundary_loops(), 0);
  EXPECT_EQ(u.num_components(), 1);
}

TEST(Subdivide, MidpointsCentresAndOrientation) {
  const Mesh patch = test::make_planar_mixed_patch();
  const Topology& t = *patch.topology;
  const Subdivision s = subdivide_polygons(t);
  const Positions x = subdivide_positions(s, patch.positions);
  const int nv = t.num_vertices(), ne = static_cast<int>(t.edges().size());
  EXPECT_EQ(x.topRows(nv), patch.positions);
  for (int e = 0; e < ne; ++e) {
    const auto [a, b] = t.edges()[e];
    EXPECT_LE((x.row(nv + e) - 0.5 * (patch.positions.row(a) + patch.positions.row(b))).norm(), 1e-15);
  }
  for (int f = 0; f < t.num_faces(); ++f) {
    Eigen::RowVector3d centre = Eigen::RowVector3d::Zero();
    for (int v : t.face(f)) centre += patch.positions.row(v);
    centre /= t.face_size(f);
    EXPECT_LE((x.row(nv + ne + f) - centre).norm(), 1e-15);
    // Children tile the parent (planar): same total vector area, each facing the same way.
    const Eigen::Vector3d parent = face_vector_area(t, patch.positions, f);
    Eigen::Vector3d children = Eigen::Vector3d::Zero();
    for (int k = 0; k < t.face_size(f); ++k) {
      const Eigen::Vector3d child = face_vector_area(*s.topology, x, t.face_start()[f] + k);
      EXPECT_GT(child.dot(parent), 0) << "face " << f << " child " << k;
      EXPECT_EQ(s.topology->face(t.face_start()[f] + k)[0], t.face(f)[k]);
      children += child;
    }
    EXPECT_LE((children - parent).norm(), 1e-12 * parent.norm());
  }
  EXPECT_EQ(s.topology->num_boundary_loops(), 1);
}

TEST(Subdivide, WrongPositionCountIsAnError) {
  const Subdivision s = subdivide_polygons(*make_quad_grid(2, 2).topology);
  EXPECT_THROW(subdivide_positions(s, Positions::Zero(4, 3)), Error);
}

}  // namespace
}  // namespace sk
