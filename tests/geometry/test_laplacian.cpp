// Tests of core/laplacian: the polygon Laplacian equals an independent cotan Laplacian on
// triangle meshes, basic operator invariants, and linear precision on planar polygon meshes.
#include "core/geometry/laplacian.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "core/base/error.h"
#include "core/mesh/primitives.h"

namespace sk {
namespace {

// Quad grid, each quad split along alternating diagonals, with jittered non-planar positions.
Mesh bumpy_triangle_mesh(int nx, int ny, unsigned seed) {
  Mesh grid = make_quad_grid(nx, ny, 1.0);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  for (int v = 0; v < grid.positions.rows(); ++v) {
    grid.positions(v, 0) += jitter(rng);
    grid.positions(v, 1) += jitter(rng);
    grid.positions(v, 2) = 0.6 * std::sin(0.7 * grid.positions(v, 0)) + jitter(rng);
  }
  std::vector<std::vector<int>> triangles;
  for (int f = 0; f < grid.topology->num_faces(); ++f) {
    auto q = grid.topology->face(f);
    if (f % 2) {
      triangles.push_back({q[0], q[1], q[2]});
      triangles.push_back({q[0], q[2], q[3]});
    } else {
      triangles.push_back({q[0], q[1], q[3]});
      triangles.push_back({q[1], q[2], q[3]});
    }
  }
  return {std::make_shared<Topology>(grid.topology->num_vertices(), triangles), grid.positions};
}

// Textbook cotan Laplacian from angles (acos), independent of the fan construction.
Eigen::MatrixXd reference_cotan(const Topology& t, const Positions& x, Eigen::VectorXd& mass) {
  const int n = t.num_vertices();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
  mass = Eigen::VectorXd::Zero(n);
  for (int f = 0; f < t.num_faces(); ++f) {
    auto tri = t.face(f);
    for (int c = 0; c < 3; ++c) {
      const int a = tri[c], b = tri[(c + 1) % 3], d = tri[(c + 2) % 3];
      const Eigen::Vector3d u = (x.row(b) - x.row(a)).transpose();
      const Eigen::Vector3d v = (x.row(d) - x.row(a)).transpose();
      const double angle = std::acos(u.dot(v) / (u.norm() * v.norm()));
      const double w = 0.5 / std::tan(angle);
      K(b, d) -= w;
      K(d, b) -= w;
      K(b, b) += w;
      K(d, d) += w;
    }
    const Eigen::Vector3d e1 = (x.row(tri[1]) - x.row(tri[0])).transpose();
    const Eigen::Vector3d e2 = (x.row(tri[2]) - x.row(tri[0])).transpose();
    for (int c = 0; c < 3; ++c) mass(tri[c]) += e1.cross(e2).norm() / 6.0;
  }
  return K;
}

TEST(Laplacian, PolygonEqualsCotanOnTriangleMeshes) {
  for (unsigned seed : {1u, 2u, 3u}) {
    Mesh mesh = bumpy_triangle_mesh(9, 7, seed);
    Laplacian L = build_laplacian(*mesh.topology, mesh.positions, LaplacianKind::polygon);
    Eigen::VectorXd reference_mass;
    Eigen::MatrixXd reference = reference_cotan(*mesh.topology, mesh.positions, reference_mass);
    EXPECT_LE((Eigen::MatrixXd(L.stiffness) - reference).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LE((L.mass - reference_mass).cwiseAbs().maxCoeff(), 1e-10);
  }
}

TEST(Laplacian, PolygonOperatorInvariantsOnQuadSphere) {
  Mesh sphere = make_quad_sphere(6);
  Laplacian L = build_laplacian(*sphere.topology, sphere.positions, LaplacianKind::polygon);
  const int n = sphere.topology->num_vertices();
  Eigen::SparseMatrix<double> asym = L.stiffness - Eigen::SparseMatrix<double>(L.stiffness.transpose());
  EXPECT_LE(asym.cwiseAbs().sum(), 1e-12);
  EXPECT_LE((L.stiffness * Eigen::VectorXd::Ones(n)).cwiseAbs().maxCoeff(), 1e-12);
  Eigen::VectorXd u = Eigen::VectorXd::Random(n);
  EXPECT_GT(u.dot(L.stiffness * u), 0.0);
  // The mass approximates the sphere's area (4π) from below (inscribed polygons).
  EXPECT_NEAR(L.mass.sum(), 4 * M_PI, 0.05 * 4 * M_PI);
  EXPECT_LT(L.mass.sum(), 4 * M_PI);
  EXPECT_GT(L.mass.minCoeff(), 0.0);
}

TEST(Laplacian, PolygonHasLinearPrecisionOnPlanarJitteredQuads) {
  Mesh grid = make_quad_grid(8, 8, 1.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  const Topology& t = *grid.topology;
  for (int v = 0; v < t.num_vertices(); ++v)
    if (!t.is_boundary_vertex(v)) {
      grid.positions(v, 0) += jitter(rng);
      grid.positions(v, 1) += jitter(rng);
    }
  Laplacian L = build_laplacian(t, grid.positions, LaplacianKind::polygon);
  double area = 0;
  for (int f = 0; f < t.num_faces(); ++f) area += face_vector_area(t, grid.positions, f).norm();
  EXPECT_NEAR(L.mass.sum(), area, 1e-10 * area);
  const Eigen::VectorXd linear = 0.3 * grid.positions.col(0) - 1.7 * grid.positions.col(1);
  const Eigen::VectorXd K_linear = L.stiffness * linear;
  for (int v = 0; v < t.num_vertices(); ++v)
    if (!t.is_boundary_vertex(v)) {
      EXPECT_NEAR(K_linear(v), 0.0, 1e-12) << "vertex " << v;
    }
}

TEST(Laplacian, UniformIsTheGraphLaplacian) {
  Mesh grid = make_quad_grid(3, 2, 0.5);
  Laplacian L = build_laplacian(*grid.topology, grid.positions, LaplacianKind::uniform);
  const Eigen::MatrixXd K = L.stiffness;
  EXPECT_EQ(K(0, 0), 2.0);   // corner: 2 edge neighbours
  EXPECT_EQ(K(5, 5), 4.0);   // interior vertex (1, 1)
  EXPECT_EQ(K(5, 6), -1.0);  // edge
  EXPECT_EQ(K(5, 10), 0.0);  // quad diagonal: not an edge
  EXPECT_EQ(L.mass, Eigen::VectorXd::Ones(12));
}

TEST(Laplacian, KindNamesRoundTrip) {
  for (LaplacianKind kind : {LaplacianKind::polygon, LaplacianKind::uniform})
    EXPECT_EQ(parse_laplacian_kind(laplacian_kind_name(kind), "test"), kind);
  EXPECT_THROW(parse_laplacian_kind("cotan", "test"), Error);
}

}  // namespace
}  // namespace sk
