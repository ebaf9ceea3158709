// Tests of core/bandage and core/bandage_solver: exact answers (planes, quadratics), optimality,
// invariants, the incremental factor cache against fresh factorizations over a replayed stroke,
// keep volume (exact rest volume, its optimality condition), the LBS elbow, and clear errors for
// bad selections.
#include "core/tools/bandage/bandage.h"

#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <iostream>
#include <map>
#include <random>

#include "core/base/error.h"
#include "core/mesh/primitives.h"
#include "core/samples/procedural_arm.h"
#include "core/mesh/selection_ops.h"
#include "tests/support/test_meshes.h"

namespace sk {
namespace {

using test::ball_selection;
using test::crumple;

// Grid vertices (i, j) with lo ≤ i, j ≤ hi on an (n+1)² grid.
VertexWeights patch_selection(int n, int lo, int hi) {
  VertexWeights w = VertexWeights::Zero((n + 1) * (n + 1));
  for (int j = lo; j <= hi; ++j)
    for (int i = lo; i <= hi; ++i) w(j * (n + 1) + i) = 1.0;
  return w;
}

double energy(const Eigen::SparseMatrix<double>& A, const Positions& x) {
  const Eigen::MatrixXd X = x;
  return (X.transpose() * (A * X)).trace();
}

TEST(Bandage, UnselectedVerticesAreBitForBitUnchanged) {
  Mesh sphere = make_quad_sphere(8);
  const VertexWeights sel = ball_selection(sphere.positions, {0, 0, 1}, 0.6);
  const Positions input = crumple(sphere.positions, VertexWeights::Ones(sel.size()), 0.05, 1);
  const Positions out = bandage(sphere.topology, sphere.positions, input, sel, {});
  int moved = 0;
  for (int v = 0; v < input.rows(); ++v) {
    if (sel(v) > 0) {
      moved += (out.row(v) - input.row(v)).norm() > 1e-6;
    } else {
      EXPECT_EQ(std::memcmp(out.row(v).data(), input.row(v).data(), 3 * sizeof(double)), 0);
    }
  }
  EXPECT_GT(moved, sel.sum() / 2);  // the fill really moved the crumpled vertices
}

TEST(Bandage, CrumpledPatchOfAFlatGridComesOutFlat) {
  const int n = 16;
  Mesh grid = make_quad_grid(n, n, 0.5);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.1, 0.1);
  for (int v = 0; v < grid.positions.rows(); ++v) {  // irregular but planar quads
    grid.positions(v, 0) += jitter(rng);
    grid.positions(v, 1) += jitter(rng);
  }
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 0.5).normalized()).toRotationMatrix();
  const Positions rest = (grid.positions * R.transpose()).rowwise() + Eigen::RowVector3d(3, -1, 2);
  const Eigen::Vector3d normal = R.col(2);
  const double offset = normal.dot(Eigen::Vector3d(3, -1, 2));
  const VertexWeights sel = patch_selection(n, 5, 11);
  const Positions input = crumple(rest, sel, 0.3, 2);
  for (LaplacianKind kind : {LaplacianKind::polygon, LaplacianKind::uniform})
    for (int power : {1, 2, 3}) {
      const Positions out = bandage(grid.topology, rest, input, sel, {power, kind});
      double worst = 0;
      for (int v = 0; v < out.rows(); ++v)
        worst = std::max(worst, std::abs(out.row(v).dot(normal) - offset));
      EXPECT_LE(worst, 1e-9) << laplacian_kind_name(kind) << " power " << power;
    }
}

TEST(Bandage, ThinPlateReproducesAQuadraticHeightField) {
  const int n = 20;
  Mesh grid = make_quad_grid(n, n, 1.0);
  Positions height = grid.positions;
  for (int v = 0; v < height.rows(); ++v) {
    height(v, 0) -= 10;
    height(v, 1) -= 10;
    height(v, 2) = 0.03 * height(v, 0) * height(v, 0) - 0.05 * height(v, 1) * height(v, 1);
  }
  const VertexWeights sel = patch_selection(n, 5, 15);
  const Positions input = crumple(height, sel, 0.5, 3);
  const Positions out =
      bandage(grid.topology, grid.positions, input, sel, {2, LaplacianKind::uniform});
  EXPECT_LE((out - height).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT((input - height).cwiseAbs().maxCoeff(), 0.1);
}

TEST(Bandage, SolutionMinimisesTheEnergyOverTheFreeVertices) {
  Mesh sphere = make_quad_sphere(8);
  const VertexWeights sel = ball_selection(sphere.positions, {1, 0, 0}, 0.8);
  const Positions input = crumple(sphere.positions * 1.3, VertexWeights::Ones(sel.size()), 0.1, 4);
  for (int power : {1, 2, 3}) {
    const BandageOptions options{power, LaplacianKind::polygon, false};
    const Eigen::SparseMatrix<double> A = bandage_energy_matrix(
        build_laplacian(*sphere.topology, sphere.positions, options.laplacian), power);
    const Positions out = bandage(sphere.topology, sphere.positions, input, sel, options);
    const Eigen::MatrixXd gradient = A * Eigen::MatrixXd(out);
    const Eigen::MatrixXd input_gradient = A * Eigen::MatrixXd(input);
    double worst = 0, scale = 0;
    for (int v = 0; v < out.rows(); ++v)
      if (sel(v) > 0) {
        worst = std::max(worst, gradient.row(v).norm());
        scale = std::max(scale, input_gradient.row(v).norm());
      }
    EXPECT_LE(worst, 1e-9 * scale) << "power " << power;
    const double e0 = energy(A, out);
    std::mt19937 rng(power);
    for (int trial = 0; trial < 5; ++trial) {
      const Positions perturbed = crumple(out, sel, 1e-3, rng());
      EXPECT_GT(energy(A, perturbed), e0) << "power " << power;
    }
  }
}

TEST(Bandage, SoftSelectionBlendsWithTheInputByWeight) {
  Mesh sphere = make_quad_sphere(8);
  VertexWeights hard = ball_selection(sphere.positions, {0, 1, 0}, 0.7);
  const Positions input = crumple(sphere.positions, hard, 0.1, 5);
  VertexWeights soft = hard;
  for (int v = 0; v < soft.size(); ++v)
    if (soft(v) > 0) soft(v) = 0.25 + 0.5 * (v % 2);
  BandageSolver solver(sphere.topology, sphere.positions);
  const Positions full = solver.solve(input, hard);
  const Positions blended = solver.solve(input, soft);
  for (int v = 0; v < soft.size(); ++v) {
    const Eigen::RowVector3d expected = soft(v) * full.row(v) + (1 - soft(v)) * input.row(v);
    EXPECT_LE((blended.row(v) - expected).norm(), 1e-12) << v;
  }
}

TEST(Bandage, RigidMotionOfTheInputMovesTheResultRigidly) {
  Mesh sphere = make_quad_sphere(8);
  const VertexWeights sel = ball_selection(sphere.positions, {0, 0, -1}, 0.7);
  const Positions input = crumple(sphere.positions, sel, 0.1, 6);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, 1, -2).normalized())
                                .toRotationMatrix();
  const Eigen::RowVector3d t(5, -2, 7);
  for (bool keep_volume : {false, true}) {  // rigid motions keep the volume too
    BandageSolver solver(sphere.topology, sphere.positions);
    solver.set_keep_volume(keep_volume);
    const Positions out = solver.solve(input, sel);
    BandageStats stats;
    const Positions moved = solver.solve((input * R.transpose()).rowwise() + t, sel, &stats);
    EXPECT_EQ(stats.update, DirichletUpdate::solve_only);
    const Positions expected = (out * R.transpose()).rowwise() + t;
    EXPECT_LE((moved - expected).cwiseAbs().maxCoeff(), keep_volume ? 1e-8 : 1e-10);
  }
}

// A replayed stroke: growing dabs, erasing (shrinking), a jump to a new stroke elsewhere. Every
// result of the cached, incrementally updated solver must equal a fresh factorization.
TEST(Bandage, IncrementalUpdatesMatchFreshFactorizationsOverAStroke) {
  Mesh sphere = make_quad_sphere(14);
  const Positions input = crumple(sphere.positions, VertexWeights::Ones(sphere.positions.rows()),
                                  0.02, 7);
  BandageSolver solver(sphere.topology, sphere.positions);
  VertexWeights sel = VertexWeights::Zero(input.rows());
  int updates = 0, shrinking_updates = 0, refactors = 0, solve_only = 0;
  for (int dab = 0; dab < 100; ++dab) {
    const double t = 0.05 * dab;
    Eigen::Vector3d centre(std::cos(t), std::sin(t), 0.2 * std::sin(3 * t));
    if (dab >= 60) centre = Eigen::Vector3d(0.05 * (dab - 60) - 0.5, 0.3, -1);  // the jump
    if (dab == 60) sel.setZero();
    const double radius = 0.12 + 0.002 * (dab % 20);
    const VertexWeights ball = ball_selection(sphere.positions, centre.normalized(), radius);
    if (dab % 10 == 7 && dab > 0) {
      sel = (sel - ball).cwiseMax(0.0);  // eraser dab
    } else if (dab % 10 != 8) {         // (every 10th dab repeats the same selection)
      sel = sel.cwiseMax(ball);
    }
    if (sel.sum() == 0) continue;
    BandageStats stats;
    const Positions incremental = solver.solve(input, sel, &stats);
    const Positions fresh = bandage(sphere.topology, sphere.positions, input, sel, {});
    const double error = (incremental - fresh).norm() / fresh.norm();
    ASSERT_LE(error, 1e-9) << "dab " << dab << " (" << dirichlet_update_name(stats.update) << ")";
    updates += stats.update == DirichletUpdate::update;
    shrinking_updates += stats.update == DirichletUpdate::update && stats.removed > 0;
    refactors += stats.update == DirichletUpdate::refactor;
    solve_only += stats.update == DirichletUpdate::solve_only;
  }
  RecordProperty("updates", updates);
  RecordProperty("refactors", refactors);
  std::cout << "updates " << updates << " (shrinking " << shrinking_updates << "), refactors "
            << refactors << ", solve-only " << solve_only << '\n';
  EXPECT_GE(updates, 50);
  EXPECT_GE(shrinking_updates, 3);
  EXPECT_GE(refactors, 2);  // the first dab and the jump at least
  EXPECT_GE(solve_only, 5);
}

TEST(Bandage, EmptySelectionIsANoOpWithAMessage) {
  Mesh sphere = make_quad_sphere(4);
  BandageStats stats;
  const Positions out = bandage(sphere.topology, sphere.positions, sphere.positions,
                                VertexWeights::Zero(sphere.positions.rows()), {}, &stats);
  EXPECT_EQ(out, sphere.positions);
  EXPECT_EQ(stats.update, DirichletUpdate::none);
  EXPECT_NE(stats.message.find("empty selection"), std::string::npos);
}

TEST(Bandage, SelectionCoveringAWholeComponentIsRefused) {
  // Two separate grids; the selection covers all of the second one.
  Mesh a = make_quad_grid(3, 3), b = make_quad_grid(2, 2);
  const int na = static_cast<int>(a.positions.rows());
  std::vector<std::vector<int>> faces = test::faces_of(*a.topology);
  for (auto& face : test::faces_of(*b.topology, na)) faces.push_back(std::move(face));
  Positions x(na + b.positions.rows(), 3);
  x << a.positions, (b.positions.rowwise() + Eigen::RowVector3d(10, 0, 0));
  auto topology = std::make_shared<Topology>(static_cast<int>(x.rows()), faces);
  VertexWeights sel = VertexWeights::Zero(x.rows());
  sel.tail(b.positions.rows()).setOnes();
  sel(5) = 1;
  try {
    bandage(topology, x, x, sel, {});
    FAIL() << "expected sk::Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where(), "selection");
    EXPECT_NE(e.problem().find("all 9 vertices of connected component 1"), std::string::npos)
        << e.what();
  }
  sel(na) = 0;  // one anchor vertex left: solvable
  EXPECT_NO_THROW(bandage(topology, x, x, sel, {}));
}

TEST(Bandage, BadInputGivesClearErrors) {
  Mesh sphere = make_quad_sphere(4);
  const int n = static_cast<int>(sphere.positions.rows());
  BandageSolver solver(sphere.topology, sphere.positions);
  auto problem = [&](const Positions& x, const VertexWeights& w) -> std::string {
    try {
      solver.solve(x, w);
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(problem(sphere.positions, VertexWeights::Ones(n - 1)).find("selection: has"),
            std::string::npos);
  VertexWeights bad = VertexWeights::Zero(n);
  bad(3) = 1.5;
  EXPECT_NE(problem(sphere.positions, bad).find("vertex 3 is not in [0, 1]"), std::string::npos);
  bad(3) = std::nan("");
  EXPECT_NE(problem(sphere.positions, bad).find("vertex 3"), std::string::npos);
  Positions nan_input = sphere.positions;
  nan_input(2, 1) = std::numeric_limits<double>::infinity();
  VertexWeights sel = VertexWeights::Zero(n);
  sel(2) = 1;
  EXPECT_NE(problem(nan_input, sel).find("positions: vertex 2 is NaN or Inf"), std::string::npos);
  EXPECT_THROW(BandageSolver(sphere.topology, sphere.positions, {4, LaplacianKind::polygon}),
               Error);
}

TEST(Bandage, CacheKeyMatchesOnlyTheSameSetup) {
  Mesh sphere = make_quad_sphere(4);
  BandageSolver solver(sphere.topology, sphere.positions, {2, LaplacianKind::polygon});
  EXPECT_TRUE(solver.matches(sphere.topology, sphere.positions, {2, LaplacianKind::polygon}));
  EXPECT_FALSE(solver.matches(sphere.topology, sphere.positions, {3, LaplacianKind::polygon}));
  EXPECT_FALSE(solver.matches(sphere.topology, sphere.positions, {2, LaplacianKind::uniform}));
  EXPECT_FALSE(solver.matches(sphere.topology, sphere.positions * 2, {2, LaplacianKind::polygon}));
  auto other = std::make_shared<Topology>(*sphere.topology);
  EXPECT_FALSE(solver.matches(other, sphere.positions, {2, LaplacianKind::polygon}));
}

}  // namespace
}  // namespace sk

namespace sk {
namespace {

// Triangles of the polygons (fan split), for the intersection test.
std::vector<std::array<int, 3>> fan_triangles(const Topology& t) {
  std::vector<std::array<int, 3>> tris;
  for (int f = 0; f < t.num_faces(); ++f) {
    auto face = t.face(f);
    for (size_t k = 1; k + 1 < face.size(); ++k) tris.push_back({face[0], face[k], face[k + 1]});
  }
  return tris;
}

// Möller–Trumbore: does the open segment p→q cross the interior of triangle (a, b, c)?
bool segment_hits_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q,
                           const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c) {
  const Eigen::Vector3d d = q - p, e1 = b - a, e2 = c - a;
  const Eigen::Vector3d h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-14 * d.norm() * e1.norm() * e2.norm()) return false;
  const Eigen::Vector3d s = p - a;
  const double u = s.dot(h) / det;
  const Eigen::Vector3d qv = s.cross(e1);
  const double v = d.dot(qv) / det;
  const double t = e2.dot(qv) / det;
  constexpr double eps = 1e-9;
  return u > eps && v > eps && u + v < 1 - eps && t > eps && t < 1 - eps;
}

// Intersecting pairs of non-adjacent triangles. Candidates come from a uniform grid of cells about
// twice the mean triangle size; a pair is tested once, in the first cell both boxes share.
std::vector<std::array<int, 2>> intersecting_pairs(const Topology& t, const Positions& x) {
  const auto tris = fan_triangles(t);
  std::vector<Eigen::AlignedBox3d> boxes(tris.size());
  double mean_size = 0;
  for (size_t i = 0; i < tris.size(); ++i) {
    for (int v : tris[i]) boxes[i].extend(x.row(v).transpose());
    mean_size += boxes[i].diagonal().norm() / static_cast<double>(tris.size());
  }
  const double cell = 2 * mean_size;
  const Eigen::Vector3d origin = x.colwise().minCoeff().transpose();
  auto cell_range = [&](const Eigen::AlignedBox3d& box) {
    const Eigen::Array3i lo = ((box.min() - origin) / cell).array().floor().cast<int>();
    const Eigen::Array3i hi = ((box.max() - origin) / cell).array().floor().cast<int>();
    return std::make_pair(lo, hi);
  };
  std::map<std::array<int, 3>, std::vector<int>> grid;
  for (size_t i = 0; i < tris.size(); ++i) {
    const auto [lo, hi] = cell_range(boxes[i]);
    for (int cx = lo.x(); cx <= hi.x(); ++cx)
      for (int cy = lo.y(); cy <= hi.y(); ++cy)
        for (int cz = lo.z(); cz <= hi.z(); ++cz) grid[{cx, cy, cz}].push_back(static_cast<int>(i));
  }
  auto P = [&](int v) -> Eigen::Vector3d { return x.row(v).transpose(); };
  std::vector<std::array<int, 2>> pairs;
  for (const auto& [key, members] : grid)
    for (size_t a = 0; a < members.size(); ++a)
      for (size_t b = a + 1; b < members.size(); ++b) {
        const int i = members[a], j = members[b];
        if (!boxes[i].intersects(boxes[j])) continue;
        const auto [lo_i, hi_i] = cell_range(boxes[i]);
        const auto [lo_j, hi_j] = cell_range(boxes[j]);
        const Eigen::Array3i first = lo_i.max(lo_j);
        if (first.x() != key[0] || first.y() != key[1] || first.z() != key[2]) continue;
        const auto &A = tris[i], &B = tris[j];
        bool shares = false;
        for (int u : A)
          for (int w : B) shares |= u == w;
        if (shares) continue;
        bool hit = false;
        for (int k = 0; k < 3 && !hit; ++k)
          hit = segment_hits_triangle(P(A[k]), P(A[(k + 1) % 3]), P(B[0]), P(B[1]), P(B[2])) ||
                segment_hits_triangle(P(B[k]), P(B[(k + 1) % 3]), P(A[0]), P(A[1]), P(A[2]));
        if (hit) pairs.push_back({i, j});
      }
  return pairs;
}

// Vertices of the triangles that take part in a self-intersection: the region a rigger paints.
VertexWeights intersecting_vertices(const Topology& t, const Positions& x) {
  const auto tris = fan_triangles(t);
  VertexWeights w = VertexWeights::Zero(x.rows());
  for (const auto& [i, j] : intersecting_pairs(t, x))
    for (int v : {tris[i][0], tris[i][1], tris[i][2], tris[j][0], tris[j][1], tris[j][2]}) w(v) = 1;
  return w;
}

int self_intersections(const Topology& t, const Positions& x) {
  return static_cast<int>(intersecting_pairs(t, x).size());
}

// Volume of the solid a closed surface bounds: every point with winding number ≥ 1 counts once
// (the signed volume counts an interpenetrated region twice). Midpoint rule over a resolution²
// grid of +z rays; along a ray the winding number steps by −sign(n_z) at every crossing.
double solid_volume(const Topology& t, const Positions& x, int resolution) {
  const Eigen::RowVector3d lo = x.colwise().minCoeff(), hi = x.colwise().maxCoeff();
  const double dx = (hi.x() - lo.x()) / resolution, dy = (hi.y() - lo.y()) / resolution;
  auto cell = [&](double coordinate, double origin, double size, bool upper) {
    const double c = (coordinate - origin) / size - 0.5;
    return std::clamp(static_cast<int>(upper ? std::ceil(c) : std::floor(c)), 0, resolution - 1);
  };
  std::vector<std::vector<std::pair<double, int>>> rays(static_cast<size_t>(resolution * resolution));
  for (const auto& tri : fan_triangles(t)) {
    const Eigen::RowVector3d a = x.row(tri[0]), b = x.row(tri[1]), c = x.row(tri[2]);
    const double area2 = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (area2 == 0) continue;
    for (int i = cell(std::min({a.x(), b.x(), c.x()}), lo.x(), dx, false);
         i <= cell(std::max({a.x(), b.x(), c.x()}), lo.x(), dx, true); ++i)
      for (int j = cell(std::min({a.y(), b.y(), c.y()}), lo.y(), dy, false);
           j <= cell(std::max({a.y(), b.y(), c.y()}), lo.y(), dy, true); ++j) {
        const double px = lo.x() + (i + 0.5) * dx, py = lo.y() + (j + 0.5) * dy;
        const double wa = ((b.x() - px) * (c.y() - py) - (c.x() - px) * (b.y() - py)) / area2;
        const double wb = ((c.x() - px) * (a.y() - py) - (a.x() - px) * (c.y() - py)) / area2;
        if (wa < 0 || wb < 0 || wa + wb > 1) continue;
        rays[static_cast<size_t>(i * resolution + j)].push_back(
            {wa * a.z() + wb * b.z() + (1 - wa - wb) * c.z(), area2 > 0 ? -1 : 1});
      }
  }
  double inside_length = 0;
  for (auto& ray : rays) {
    std::sort(ray.begin(), ray.end());
    int winding = 0;
    for (size_t k = 0; k + 1 < ray.size(); ++k)
      if ((winding += ray[k].second) >= 1) inside_length += ray[k + 1].first - ray[k].first;
  }
  return inside_length * dx * dy;
}

struct Elbow {
  Arm arm;
  Positions posed;
  double rest_volume;
};

Elbow lbs_elbow_at_90_degrees() {
  ArmParams params;
  params.rings = 60;
  params.segments = 24;
  Elbow e{make_arm(params), {}, 0};
  e.posed = pose_arm(e.arm, 90, 0);
  e.rest_volume = enclosed_volume(*e.arm.rest.topology, e.arm.rest.positions);
  return e;
}

// What a rigger paints: the triangles that take part in a self-intersection, grown by `rings`.
VertexWeights painted_collapse(const Elbow& e, int rings) {
  const Topology& t = *e.arm.rest.topology;
  VertexWeights sel = intersecting_vertices(t, e.posed);
  for (int ring = 0; ring < rings; ++ring) grow_selection(sel, t);
  return sel;
}

TEST(Bandage, SolidVolumeAgreesWithTheSignedVolumeWithoutInterpenetration) {
  const Elbow e = lbs_elbow_at_90_degrees();
  const Topology& t = *e.arm.rest.topology;
  EXPECT_NEAR(solid_volume(t, e.arm.rest.positions, 300), e.rest_volume, 1e-3 * e.rest_volume);
  // The LBS fold interpenetrates: the signed volume counts the overlap twice.
  EXPECT_LT(solid_volume(t, e.posed, 300), enclosed_volume(t, e.posed) - 1e-3 * e.rest_volume);
}

// The LBS elbow bent 90° self-intersects on the inner side. Painting the intersecting region plus
// two rings and bandaging removes every intersection. Volume: the plain ‖LX‖² fill of absolute
// positions contracts a tube (Δ²X ≠ 0 on a cylinder), so it does NOT bring the volume closer to
// the rest (measured, of rest: LBS 0.987 signed / 0.985 solid, bandaged 0.975); keep volume
// (next test) does. This test records both and bounds the loss so a collapsing fill fails.
TEST(Bandage, CollapsedLbsElbowIsFilledWithoutSelfIntersection) {
  const Elbow e = lbs_elbow_at_90_degrees();
  const Topology& t = *e.arm.rest.topology;
  const VertexWeights sel = painted_collapse(e, 2);
  ASSERT_GT(intersecting_vertices(t, e.posed).sum(), 10) << "LBS should self-intersect there";
  const Positions fixed = bandage(e.arm.rest.topology, e.arm.rest.positions, e.posed, sel, {});
  const double posed_ratio = enclosed_volume(t, e.posed) / e.rest_volume;
  const double fixed_ratio = enclosed_volume(t, fixed) / e.rest_volume;
  const int posed_hits = self_intersections(t, e.posed);
  const int fixed_hits = self_intersections(t, fixed);
  std::cout << "elbow 90°: volume / rest: LBS " << posed_ratio << " (solid "
            << solid_volume(t, e.posed, 300) / e.rest_volume << "), bandaged " << fixed_ratio
            << "; self-intersecting triangle pairs: LBS " << posed_hits << ", bandaged "
            << fixed_hits << '\n';
  RecordProperty("lbs_volume_ratio", std::to_string(posed_ratio));
  RecordProperty("bandaged_volume_ratio", std::to_string(fixed_ratio));
  EXPECT_GT(posed_hits, 0);
  EXPECT_EQ(fixed_hits, 0);
  EXPECT_GT(fixed_ratio, 0.96);
}

// The elbow requirement: no self-intersection and a volume closer to the rest than the
// LBS input, measured both ways (signed, and solid so the input's overlap is not double-counted).
// Painted: the collapse plus 4 rings (with 2 rings the restored volume bulges into the forearm).
TEST(Bandage, KeepVolumeBandagesTheElbowCloserToTheRestVolume) {
  const Elbow e = lbs_elbow_at_90_degrees();
  const Topology& t = *e.arm.rest.topology;
  BandageOptions options;
  options.keep_volume = true;
  BandageStats stats;
  const Positions fixed = bandage(e.arm.rest.topology, e.arm.rest.positions, e.posed,
                                  painted_collapse(e, 4), options, &stats);
  EXPECT_TRUE(stats.message.empty()) << stats.message;
  const double posed_signed = enclosed_volume(t, e.posed), posed_solid = solid_volume(t, e.posed, 300);
  const double fixed_signed = enclosed_volume(t, fixed), fixed_solid = solid_volume(t, fixed, 300);
  const int fixed_intersections = self_intersections(t, fixed);
  std::cout << "elbow 90°, keep volume: volume / rest: LBS " << posed_signed / e.rest_volume
            << " signed, " << posed_solid / e.rest_volume << " solid; bandaged "
            << fixed_signed / e.rest_volume << " signed, " << fixed_solid / e.rest_volume
            << " solid; self-intersecting pairs " << fixed_intersections << '\n';
  EXPECT_EQ(fixed_intersections, 0);
  EXPECT_NEAR(fixed_signed, e.rest_volume, 1e-10 * e.rest_volume);
  EXPECT_LT(std::abs(fixed_signed - e.rest_volume), std::abs(posed_signed - e.rest_volume));
  EXPECT_LT(std::abs(fixed_solid - e.rest_volume), std::abs(posed_solid - e.rest_volume));
  EXPECT_GT(stats.volume_change, 0.02);  // the plain fill had lost about 3.4%
}

// The unit sphere's cap around (0, 0, 1) pushed in: each selected vertex moves down by `depth`
// times one minus its distance from the pole over `radius`.
Positions dent_cap(const Positions& sphere, const VertexWeights& selection, double radius, double depth) {
  Positions dented = sphere;
  for (int v = 0; v < dented.rows(); ++v)
    if (selection(v) > 0)
      dented(v, 2) -= depth * (1 - (dented.row(v) - Eigen::RowVector3d(0, 0, 1)).norm() / radius);
  return dented;
}

// Keep volume on a sphere whose cap was pushed in: the rest volume comes back exactly, only the
// painted vertices move, and the result satisfies the constrained optimality condition
// (A X)_F = λ ∇V_F — the energy gradient is parallel to the volume gradient on the free set.
TEST(Bandage, KeepVolumeRestoresTheRestVolumeAtTheConstrainedOptimum) {
  const Mesh sphere = make_quad_sphere(10);
  const Topology& t = *sphere.topology;
  const VertexWeights sel = ball_selection(sphere.positions, {0, 0, 1}, 0.9);
  const Positions dented = dent_cap(sphere.positions, sel, 0.9, 0.3);
  BandageOptions options;
  options.keep_volume = true;
  const Positions out = bandage(sphere.topology, sphere.positions, dented, sel, options);
  const double rest_volume = enclosed_volume(t, sphere.positions);
  EXPECT_NEAR(enclosed_volume(t, out), rest_volume, 1e-12 * rest_volume);
  for (int v = 0; v < out.rows(); ++v) {
    if (sel(v) == 0) {
      EXPECT_EQ(std::memcmp(out.row(v).data(), dented.row(v).data(), 24), 0);
    }
  }

  const Eigen::SparseMatrix<double> A = bandage_energy_matrix(
      build_laplacian(t, normalize_to_unit_diagonal(sphere.positions).positions,
                      LaplacianKind::polygon), 2);
  const Eigen::MatrixXd energy_gradient = A * Eigen::MatrixXd(out);
  Eigen::MatrixXd volume_gradient = Eigen::MatrixXd::Zero(out.rows(), 3);
  for (const auto& tri : fan_triangles(t)) {
    const Eigen::RowVector3d a = out.row(tri[0]), b = out.row(tri[1]), c = out.row(tri[2]);
    volume_gradient.row(tri[0]) += b.cross(c) / 6;
    volume_gradient.row(tri[1]) += c.cross(a) / 6;
    volume_gradient.row(tri[2]) += a.cross(b) / 6;
  }
  double gg = 0, eg = 0;
  for (int v = 0; v < out.rows(); ++v)
    if (sel(v) > 0) {
      gg += volume_gradient.row(v).squaredNorm();
      eg += energy_gradient.row(v).dot(volume_gradient.row(v));
    }
  const double lambda = eg / gg;
  double residual = 0, scale = 0;
  for (int v = 0; v < out.rows(); ++v)
    if (sel(v) > 0) {
      residual = std::max(residual, (energy_gradient.row(v) - lambda * volume_gradient.row(v)).norm());
      scale = std::max(scale, energy_gradient.row(v).norm());
    }
  EXPECT_GT(scale, 0);
  EXPECT_LE(residual, 1e-6 * scale);
}

TEST(Bandage, KeepVolumeOnAnOpenMeshSaysSoAndKeepsThePlainFill) {
  const int n = 12;
  const Mesh grid = make_quad_grid(n, n, 0.5);
  const VertexWeights sel = patch_selection(n, 4, 8);
  const Positions input = crumple(grid.positions, sel, 0.2, 9);
  BandageOptions options;
  const Positions plain = bandage(grid.topology, grid.positions, input, sel, options);
  options.keep_volume = true;
  BandageStats stats;
  const Positions kept = bandage(grid.topology, grid.positions, input, sel, options, &stats);
  EXPECT_NE(stats.message.find("open"), std::string::npos) << stats.message;
  EXPECT_EQ(kept, plain);
}

// Cross-product matrix: cross_matrix(v) * w = v × w.
Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// The constrained optimum computed independently of the solver: Newton's method on the whole
// optimality system (A X)_F = μ ∇V_F(X), V(X) = V_rest, with the exact Hessian of the volume,
// assembled densely and solved by LU, from the plain fill until the step is at rounding level.
Positions dense_keep_volume_optimum(const Topology& t, const Eigen::SparseMatrix<double>& A,
                                    const Positions& filled, const std::vector<int>& free,
                                    double rest_volume) {
  const int f = static_cast<int>(free.size());
  std::vector<int> index(static_cast<size_t>(filled.rows()), -1);
  for (int i = 0; i < f; ++i) index[static_cast<size_t>(free[static_cast<size_t>(i)])] = i;
  const Eigen::MatrixXd A_dense = Eigen::MatrixXd(A);
  Positions x = filled;
  double mu = 0;
  for (int iteration = 0; iteration < 50; ++iteration) {
    Eigen::MatrixXd gradient = Eigen::MatrixXd::Zero(x.rows(), 3);
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3 * f + 1, 3 * f + 1);
    for (const auto& tri : fan_triangles(t)) {
      for (size_t k = 0; k < 3; ++k) {
        const int a = tri[k], b = tri[(k + 1) % 3], c = tri[(k + 2) % 3];
        const Eigen::Vector3d xb = x.row(b).transpose(), xc = x.row(c).transpose();
        gradient.row(a) += xb.cross(xc).transpose() / 6;
        // ∂/∂b (b × c) = −[c]×, ∂/∂c (b × c) = [b]×.
        const int a_index = index[static_cast<size_t>(a)], b_index = index[static_cast<size_t>(b)];
        const int c_index = index[static_cast<size_t>(c)];
        if (a_index < 0) continue;
        if (b_index >= 0) J.block<3, 3>(3 * a_index, 3 * b_index) += mu * cross_matrix(xc) / 6;
        if (c_index >= 0) J.block<3, 3>(3 * a_index, 3 * c_index) -= mu * cross_matrix(xb) / 6;
      }
    }
    Eigen::VectorXd residual(3 * f + 1);
    const Eigen::MatrixXd energy_gradient = A_dense * Eigen::MatrixXd(x);
    for (int i = 0; i < f; ++i) {
      const int v = free[static_cast<size_t>(i)];
      for (int d = 0; d < 3; ++d) {
        residual(3 * i + d) = energy_gradient(v, d) - mu * gradient(v, d);
        J(3 * i + d, 3 * f) = -gradient(v, d);
        J(3 * f, 3 * i + d) = gradient(v, d);
        for (int j = 0; j < f; ++j)
          J(3 * i + d, 3 * j + d) += A_dense(v, free[static_cast<size_t>(j)]);
      }
    }
    residual(3 * f) = enclosed_volume(t, x) - rest_volume;
    const Eigen::VectorXd step = J.partialPivLu().solve(-residual);
    for (int i = 0; i < f; ++i)
      x.row(free[static_cast<size_t>(i)]) += step.segment<3>(3 * i).transpose();
    mu += step(3 * f);
    if (step.head(3 * f).cwiseAbs().maxCoeff() <= 1e-15 * bounding_box_diagonal(x)) break;
  }
  return x;
}

// Keep volume against the dense Newton solve of its optimality system, on a dented sphere: the
// solver's result is the constrained optimum to 1e-8 of the mesh size (it stops once a step moves
// the shape by less than 1e-7 of it, and each step contracts the distance left).
TEST(Bandage, KeepVolumeEqualsADenseNewtonSolveOfItsOptimalityConditions) {
  const Mesh sphere = make_quad_sphere(8);
  const Topology& t = *sphere.topology;
  const VertexWeights sel = ball_selection(sphere.positions, {0, 0, 1}, 1.0);
  const Positions dented = dent_cap(sphere.positions, sel, 1.0, 0.4);
  const Positions filled = bandage(sphere.topology, sphere.positions, dented, sel, {});
  BandageOptions options;
  options.keep_volume = true;
  BandageStats stats;
  const Positions kept = bandage(sphere.topology, sphere.positions, dented, sel, options, &stats);
  std::vector<int> free;
  for (int v = 0; v < sel.size(); ++v)
    if (sel(v) > 0) free.push_back(v);
  const Eigen::SparseMatrix<double> A = bandage_energy_matrix(
      build_laplacian(t, normalize_to_unit_diagonal(sphere.positions).positions,
                      LaplacianKind::polygon), 2);
  const double rest_volume = enclosed_volume(t, sphere.positions);
  const Positions optimum = dense_keep_volume_optimum(t, A, filled, free, rest_volume);
  const double size = bounding_box_diagonal(sphere.positions);
  ASSERT_NEAR(enclosed_volume(t, optimum), rest_volume, 1e-13 * rest_volume);
  EXPECT_GT(test::max_distance(optimum, filled), 1e-2 * size);  // keep volume moved the fill
  std::cout << "keep volume against the dense Newton optimum: " << stats.volume_steps
            << " steps, largest difference " << test::max_distance(kept, optimum) / size
            << " of the mesh size\n";
  EXPECT_LE(test::max_distance(kept, optimum), 1e-8 * size);
}

}  // namespace
}  // namespace sk
