// Numerical safety: degenerate geometry through every solver. Each solver either
// returns finite positions (with its invariants intact: rest in → rest out, unselected vertices
// bit for bit) or refuses with an sk::Error; it never returns NaN/Inf and never crashes.
//
// Degenerate cases, each built on a small quad grid so that the rest of the mesh is ordinary:
// a zero-length edge, a collinear (zero-area) quad, a face collapsed to a point, a whole mesh in
// one plane (flat 1-rings everywhere), a non-manifold edge, duplicate faces, isolated vertices,
// inconsistent orientation, hundreds of components, and coordinates near the double range.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "core/tools/bandage/bandage.h"
#include "core/geometry/decal_map.h"
#include "core/base/error.h"
#include "core/geometry/laplacian.h"
#include "core/mesh/mesh.h"
#include "core/mesh/primitives.h"
#include "core/tools/relax/relax.h"
#include "core/numerics/rotation.h"
#include "core/numerics/sparse_cholesky.h"
#include "tests/support/test_meshes.h"
#include "core/tools/transfer/transfer.h"

namespace sk {
namespace {

struct Case {
  std::string name;
  TopologyPtr topology;
  Positions rest;
};

using test::faces_of;

// 6×6-vertex quad grid (5×5 quads), bent a little so that it is not flat.
Case bent_grid() {
  Mesh grid = make_quad_grid(6, 6, 1.0);
  Positions x = grid.positions;
  for (int i = 0; i < x.rows(); ++i) x(i, 2) = 0.1 * x(i, 0) * x(i, 0) - 0.05 * x(i, 1);
  return {"bent_grid", grid.topology, x};
}

Case with_faces(const std::string& name, Positions x, std::vector<std::vector<int>> faces) {
  return {name, std::make_shared<const Topology>(static_cast<int>(x.rows()), faces, name), x};
}

std::vector<Case> degenerate_cases() {
  std::vector<Case> cases;
  const Case base = bent_grid();
  const auto faces = faces_of(*base.topology);
  const int n = static_cast<int>(base.rest.rows());
  auto moved = [&](const std::string& name, const std::function<void(Positions&)>& edit) {
    Positions x = base.rest;
    edit(x);
    cases.push_back(with_faces(name, x, faces));
  };
  const std::vector<int> q = faces[12];  // an interior quad
  moved("zero_length_edge", [&](Positions& x) { x.row(q[1]) = x.row(q[0]); });
  moved("collinear_quad", [&](Positions& x) {
    for (int k = 1; k < 4; ++k) x.row(q[k]) = x.row(q[0]) + k * Eigen::RowVector3d(0.3, 0.1, 0);
  });
  moved("face_collapsed_to_a_point", [&](Positions& x) {
    for (int k = 1; k < 4; ++k) x.row(q[k]) = x.row(q[0]);
  });
  moved("flat_everywhere", [&](Positions& x) { x.col(2).setZero(); });
  moved("huge_coordinates", [&](Positions& x) { x *= 1e150; });
  moved("tiny_coordinates", [&](Positions& x) { x *= 1e-150; });

  {  // third face on an interior edge
    Positions x(n + 1, 3);
    x << base.rest, Eigen::RowVector3d(2.5, 2.5, 3.0);
    auto f = faces;
    f.push_back({q[0], q[1], n});
    cases.push_back(with_faces("non_manifold_edge", x, f));
  }
  {
    auto f = faces;
    f.push_back(q);
    cases.push_back(with_faces("duplicate_face", base.rest, f));
  }
  {
    Positions x(n + 2, 3);
    x << base.rest, Eigen::RowVector3d(9, 9, 9), Eigen::RowVector3d(-9, 0, 1);
    cases.push_back(with_faces("isolated_vertices", x, faces));
  }
  {
    auto f = faces;
    std::reverse(f[7].begin(), f[7].end());
    cases.push_back(with_faces("inconsistent_orientation", base.rest, f));
  }
  {  // 200 separate quads
    const int parts = 200;
    Positions x(4 * parts, 3);
    std::vector<std::vector<int>> f;
    for (int c = 0; c < parts; ++c) {
      const double s = 2.0 * c;
      x.row(4 * c + 0) << s, 0, 0;
      x.row(4 * c + 1) << s + 1, 0, 0.1;
      x.row(4 * c + 2) << s + 1, 1, 0;
      x.row(4 * c + 3) << s, 1, 0.2;
      f.push_back({4 * c, 4 * c + 1, 4 * c + 2, 4 * c + 3});
    }
    cases.push_back(with_faces("hundreds_of_components", x, f));
  }
  return cases;
}

// A smooth, finite deformation of the rest shape (a sculpt).
Positions sculpted(const Positions& rest) {
  Positions x = rest;
  const double scale = std::max(bounding_box_diagonal(rest), 1e-300);
  for (int i = 0; i < x.rows(); ++i) {
    const double u = rest(i, 0) / scale;
    x(i, 2) += 0.1 * scale * std::sin(3 * u) + 0.02 * scale * (i % 3);
  }
  return x;
}

// Selection: the interior of the grid around the degenerate quad (weight 1); for the
// many-component case one corner of each part.
VertexWeights selection_for(const Case& c) {
  VertexWeights w = VertexWeights::Zero(c.rest.rows());
  if (c.name == "hundreds_of_components") {
    for (int i = 0; i < w.size(); i += 4) w[i] = 1.0;  // one corner of each quad
    return w;
  }
  for (int i = 0; i < 36; ++i) {
    const int row = i / 6, col = i % 6;
    if (row >= 1 && row <= 4 && col >= 1 && col <= 4) w[i] = 1.0;
  }
  return w;
}

// Solver outcome: finite result, or an sk::Error with a message (recorded for the log).
template <typename Fn>
void expect_finite_or_refused(const std::string& what, Fn&& solve) {
  try {
    const Positions out = solve();
    EXPECT_TRUE(out.allFinite()) << what << ": NaN/Inf in the output";
  } catch (const Error& e) {
    EXPECT_FALSE(std::string(e.what()).empty());
    std::cout << "  [" << what << "] refused: " << e.what() << '\n';
  }
}

void expect_finite_laplacians(const Case& c) {
  SCOPED_TRACE(c.name);
  for (LaplacianKind kind : {LaplacianKind::polygon, LaplacianKind::uniform}) {
    const Laplacian l = build_laplacian(*c.topology, c.rest, kind);
    for (int k = 0; k < l.stiffness.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(l.stiffness, k); it; ++it)
        ASSERT_TRUE(std::isfinite(it.value())) << laplacian_kind_name(kind);
    EXPECT_TRUE(l.mass.allFinite()) << laplacian_kind_name(kind);
    EXPECT_GE(l.mass.minCoeff(), 0.0);
  }
}

TEST(NumericalSafety, LaplaciansStayFinite) {
  for (const Case& c : degenerate_cases()) expect_finite_laplacians(c);
}

// Coordinates around 1e150 (squared areas would overflow) and 1e-150 (they would underflow):
// the polygon Laplacian is built on the unit-diagonal geometry, so K is finite and equals the K
// of the unscaled mesh, and M is the unscaled M times the squared scale.
TEST(NumericalSafety, PolygonLaplacianWithHugeCoordinatesStaysFinite) {
  for (const Case& c : degenerate_cases())
    if (c.name == "huge_coordinates") expect_finite_laplacians(c);
  const Case base = bent_grid();
  const Laplacian unit = build_laplacian(*base.topology, base.rest, LaplacianKind::polygon);
  const Eigen::MatrixXd unit_k = unit.stiffness;
  for (double scale : {1e150, 1e-150}) {
    SCOPED_TRACE(scale);
    const Positions scaled = base.rest * scale;
    const Laplacian l = build_laplacian(*base.topology, scaled, LaplacianKind::polygon);
    EXPECT_LE((Eigen::MatrixXd(l.stiffness) - unit_k).cwiseAbs().maxCoeff(),
              1e-12 * unit_k.cwiseAbs().maxCoeff());
    const Eigen::VectorXd expected_mass = unit.mass * scale * scale;
    EXPECT_LE(((l.mass - expected_mass).array() / expected_mass.array()).abs().maxCoeff(), 1e-12);
  }
}

// Every polygon Laplacian, degenerate faces included, is symmetric positive semi-definite:
// sliver fan triangles keep the Gram form of the cotan matrix and zero-area polygons fall back
// to graph weights, so no face contributes negative energy (per-angle cotangent clamping did).
TEST(NumericalSafety, PolygonLaplacianIsPositiveSemiDefiniteOnDegenerateFaces) {
  for (const Case& c : degenerate_cases()) {
    SCOPED_TRACE(c.name);
    const Eigen::MatrixXd K =
        build_laplacian(*c.topology, c.rest, LaplacianKind::polygon).stiffness;
    ASSERT_LE((K - K.transpose()).cwiseAbs().maxCoeff(), 1e-12 * K.cwiseAbs().maxCoeff());
    const Eigen::VectorXd eigenvalues = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(
                                            K, Eigen::EigenvaluesOnly).eigenvalues();
    EXPECT_GE(eigenvalues.minCoeff(), -1e-10 * eigenvalues.cwiseAbs().maxCoeff());
  }
}

// Constants stay in the null space (K·1 = 0) even with degenerate faces, so the degenerate
// quads do not inject energy into the solves.
TEST(NumericalSafety, LaplacianRowsStillSumToZero) {
  for (const Case& c : degenerate_cases()) {
    SCOPED_TRACE(c.name);
    for (LaplacianKind kind : {LaplacianKind::polygon, LaplacianKind::uniform}) {
      const Laplacian l = build_laplacian(*c.topology, c.rest, kind);
      const Eigen::VectorXd row_sums = l.stiffness * Eigen::VectorXd::Ones(l.stiffness.cols());
      double scale = 0;
      for (int k = 0; k < l.stiffness.outerSize(); ++k)
        for (Eigen::SparseMatrix<double>::InnerIterator it(l.stiffness, k); it; ++it)
          scale = std::max(scale, std::abs(it.value()));
      EXPECT_LE(row_sums.cwiseAbs().maxCoeff(), 1e-9 * std::max(scale, 1.0))
          << laplacian_kind_name(kind);
    }
  }
}

TEST(NumericalSafety, NormalsAreaAndDecalMapsStayFinite) {
  for (const Case& c : degenerate_cases()) {
    SCOPED_TRACE(c.name);
    const Positions normals = vertex_normals(*c.topology, c.rest);
    ASSERT_TRUE(normals.allFinite());
    for (int i = 0; i < normals.rows(); ++i) {
      const double length = normals.row(i).norm();
      EXPECT_TRUE(length == 0.0 || std::abs(length - 1.0) < 1e-9) << "vertex " << i;
    }
    for (int f = 0; f < c.topology->num_faces(); ++f)
      ASSERT_TRUE(face_vector_area(*c.topology, c.rest, f).allFinite()) << "face " << f;
    for (int v = 0; v < c.topology->num_vertices(); ++v) {
      const DecalMap map = decal_map(*c.topology, c.rest, v);
      for (double w : span_aware_weights(map)) ASSERT_TRUE(std::isfinite(w)) << "vertex " << v;
    }
  }
  // A collinear quad has zero vector area exactly.
  const auto cases = degenerate_cases();
  const Case& collinear = cases[1];
  ASSERT_EQ(collinear.name, "collinear_quad");
  double smallest = INFINITY;
  for (int f = 0; f < collinear.topology->num_faces(); ++f)
    smallest = std::min(smallest, face_vector_area(*collinear.topology, collinear.rest, f).norm());
  EXPECT_LT(smallest, 1e-15);
}

TEST(NumericalSafety, ClosestRotationOfDegenerateMatrices) {
  std::vector<Eigen::Matrix3d> inputs;
  inputs.push_back(Eigen::Matrix3d::Zero());
  inputs.push_back(Eigen::Vector3d(1, 2, 3) * Eigen::RowVector3d(0, 1, 1));  // rank 1
  Eigen::Matrix3d rank2 = Eigen::Matrix3d::Identity();
  rank2(2, 2) = 0;
  inputs.push_back(rank2);
  inputs.push_back(-Eigen::Matrix3d::Identity());  // reflection-only input
  inputs.push_back(Eigen::Matrix3d::Identity() * 1e-300);
  inputs.push_back(Eigen::Matrix3d::Identity() * 1e300);
  for (const Eigen::Matrix3d& m : inputs) {
    const Eigen::Matrix3d r = closest_rotation(m);
    ASSERT_TRUE(r.allFinite()) << m;
    EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-9) << m;
    EXPECT_NEAR(r.determinant(), 1.0, 1e-9) << m;
  }
}

TEST(NumericalSafety, CholeskyReportsNonPositiveDefiniteMatrices) {
  // Graph Laplacian of a path: singular (constant null space) → must fail cleanly, with a reason.
  const int n = 50;
  Eigen::SparseMatrix<double> a(n, n);
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 0; i + 1 < n; ++i) {
    entries.emplace_back(i, i, 1.0);
    entries.emplace_back(i + 1, i + 1, 1.0);
    entries.emplace_back(i + 1, i, -1.0);
  }
  a.setFromTriplets(entries.begin(), entries.end());
  for (bool supernodal : {true, false}) {
    SparseCholesky cholesky(CholeskyOptions{supernodal, true});
    EXPECT_FALSE(cholesky.factor(a));
    EXPECT_FALSE(cholesky.factored());
    EXPECT_NE(cholesky.failure().find("positive definite"), std::string::npos)
        << cholesky.failure();
    EXPECT_ANY_THROW(cholesky.solve(Eigen::MatrixXd::Ones(n, 1)));
  }
  // Indefinite: a negative diagonal entry.
  Eigen::SparseMatrix<double> b(3, 3);
  b.insert(0, 0) = 1;
  b.insert(1, 1) = -1;
  b.insert(2, 2) = 1;
  SparseCholesky cholesky;
  EXPECT_FALSE(cholesky.factor(b));
  EXPECT_FALSE(cholesky.failure().empty());
}

TEST(NumericalSafety, TransferOnDegenerateGeometry) {
  for (const Case& c : degenerate_cases()) {
    SCOPED_TRACE(c.name);
    try {
      const TransferTarget target = precompute_transfer_target(c.topology, c.rest, c.name);
      const Positions sculpt = sculpted(c.rest);
      const Positions* inputs[] = {&c.rest, &sculpt};
      const TransferResult result = transfer_sculpts(target, c.rest, inputs);
      ASSERT_EQ(result.sculpts.size(), 2u);
      // Rest in → rest out, exactly (every vertex is static).
      EXPECT_EQ(result.sculpts[0], c.rest);
      EXPECT_TRUE(result.sculpts[1].allFinite()) << "NaN/Inf in the transferred sculpt";
    } catch (const Error& e) {
      std::cout << "  [transfer " << c.name << "] refused: " << e.what() << '\n';
    }
  }
}

TEST(NumericalSafety, BandageOnDegenerateGeometry) {
  for (const Case& c : degenerate_cases()) {
    SCOPED_TRACE(c.name);
    const VertexWeights selection = selection_for(c);
    const Positions current = sculpted(c.rest);
    for (int power : {1, 2}) {
      expect_finite_or_refused("bandage k=" + std::to_string(power) + " " + c.name, [&] {
        BandageOptions options;
        options.power = power;
        const Positions out = bandage(c.topology, c.rest, current, selection, options);
        for (int i = 0; i < out.rows(); ++i)
          if (selection[i] == 0) {
            EXPECT_EQ(out.row(i), current.row(i)) << "vertex " << i;
          }
        return out;
      });
    }
  }
}

// Degenerate rest geometry that still has a fill is solved, not refused: a collinear (zero-area)
// rest quad inside the selection (k = 1 used to hit "matrix is not positive definite" from the
// clamped cotangents) and rest meshes scaled by 1e-150 / 1e150 (masses and squared areas used to
// underflow / overflow into NaN). Bandage is built on the unit-diagonal rest, so scaling rest and
// pose together scales the result by the same factor.
TEST(NumericalSafety, BandageHandlesCollinearQuadsAndTinyScales) {
  for (const Case& c : degenerate_cases()) {
    if (c.name != "collinear_quad" && c.name != "tiny_coordinates" &&
        c.name != "huge_coordinates")
      continue;
    SCOPED_TRACE(c.name);
    for (int power : {1, 2}) {
      BandageOptions options;
      options.power = power;
      const Positions out = bandage(c.topology, c.rest, sculpted(c.rest), selection_for(c), options);
      EXPECT_TRUE(out.allFinite());
    }
  }
}

TEST(NumericalSafety, BandageIsEquivariantUnderExtremeUniformScales) {
  const Case base = bent_grid();
  const Positions current = sculpted(base.rest);
  const VertexWeights selection = selection_for(base);
  for (LaplacianKind kind : {LaplacianKind::polygon, LaplacianKind::uniform})
    for (int power : {1, 2, 3}) {
      SCOPED_TRACE(std::string(laplacian_kind_name(kind)) + " k=" + std::to_string(power));
      BandageOptions options;
      options.power = power;
      options.laplacian = kind;
      const Positions unit = bandage(base.topology, base.rest, current, selection, options);
      for (double scale : {1e150, 1e-150}) {
        const Positions out =
            bandage(base.topology, base.rest * scale, current * scale, selection, options);
        ASSERT_TRUE(out.allFinite()) << scale;
        EXPECT_LE((out / scale - unit).cwiseAbs().maxCoeff(), 1e-9 * unit.cwiseAbs().maxCoeff())
            << scale;
      }
    }
}

TEST(NumericalSafety, RelaxOnDegenerateGeometry) {
  for (const Case& c : degenerate_cases()) {
    SCOPED_TRACE(c.name);
    const VertexWeights selection = selection_for(c);
    const Positions current = sculpted(c.rest);
    for (RelaxSolver solver : {RelaxSolver::explicit_sweeps, RelaxSolver::implicit_local_global}) {
      const std::string what = std::string("relax ") +
                               (solver == RelaxSolver::explicit_sweeps ? "explicit " : "implicit ") +
                               c.name;
      expect_finite_or_refused(what, [&] {
        Relaxer relaxer(c.topology, c.rest);
        RelaxOptions options;
        options.solver = solver;
        const Positions out = relaxer.relax(current, selection, options);
        for (int i = 0; i < out.rows(); ++i)
          if (selection[i] == 0) {
            EXPECT_EQ(out.row(i), current.row(i)) << "vertex " << i;
          }
        return out;
      });
    }
  }
}

// Non-finite input is refused by name, never propagated.
TEST(NumericalSafety, NonFiniteInputIsRefused) {
  const Case c = bent_grid();
  Positions bad = c.rest;
  bad(14, 1) = std::numeric_limits<double>::quiet_NaN();
  const VertexWeights selection = selection_for(c);
  EXPECT_THROW(bandage(c.topology, c.rest, bad, selection, BandageOptions{}), Error);
  Relaxer relaxer(c.topology, c.rest);
  EXPECT_THROW(relaxer.relax(bad, selection, RelaxOptions{}), Error);
  EXPECT_THROW(Relaxer(c.topology, bad), Error);
  VertexWeights nan_weights = selection;
  nan_weights[14] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(bandage(c.topology, c.rest, c.rest, nan_weights, BandageOptions{}), Error);
  EXPECT_THROW(relaxer.relax(c.rest, nan_weights, RelaxOptions{}), Error);
  const TransferTarget target = precompute_transfer_target(c.topology, c.rest, "target");
  const Positions* inputs[] = {&bad};
  EXPECT_THROW(transfer_sculpts(target, c.rest, inputs), Error);
  EXPECT_THROW(precompute_transfer_target(c.topology, bad, "target"), Error);
}

}  // namespace
}  // namespace sk
