#include "core/tools/relax/relax.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <random>

#include "tests/support/baselines/delta_mush.h"
#include "core/base/error.h"
#include "core/io/io.h"
#include "core/mesh/primitives.h"
#include "core/numerics/rotation.h"
#include "tests/support/test_meshes.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

// A quad sphere with longitudinal ridges: rest detail that smoothing removes.
Mesh ridged_sphere(int n) {
  Mesh m = make_quad_sphere(n);
  for (int v = 0; v < m.positions.rows(); ++v) {
    const Eigen::RowVector3d p = m.positions.row(v);
    const double longitude = std::atan2(p.y(), p.x());
    m.positions.row(v) = p * (1.0 + 0.04 * std::sin(8 * longitude) * (1 - p.z() * p.z()));
  }
  return m;
}

// A smooth, locally near-rigid deformation: a twist about z plus a bend.
Positions twist(const Positions& x) {
  Positions y(x.rows(), 3);
  for (int v = 0; v < x.rows(); ++v) {
    const double angle = 0.3 * x(v, 2);
    const double c = std::cos(angle), s = std::sin(angle);
    y.row(v) << c * x(v, 0) - s * x(v, 1), s * x(v, 0) + c * x(v, 1), x(v, 2) + 0.1 * x(v, 0) * x(v, 0);
  }
  return y;
}

// Selected vertices whose whole 1-ring is selected (not pinned by pin_border).
VertexWeights interior(const Topology& t, const VertexWeights& selection) {
  VertexWeights w = selection;
  for (int v = 0; v < selection.size(); ++v)
    for (int j : t.ring(v))
      if (selection[j] == 0) w[v] = 0;
  return w;
}

VertexWeights cap(const Positions& x, const Eigen::RowVector3d& centre, double radius) {
  VertexWeights w(x.rows());
  for (int v = 0; v < x.rows(); ++v) w[v] = (x.row(v) - centre).norm() <= radius ? 1.0 : 0.0;
  return w;
}

Positions add_noise(const Positions& x, const VertexWeights& where, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, amplitude);
  Positions y = x;
  for (int v = 0; v < x.rows(); ++v)
    if (where[v] > 0)
      for (int c = 0; c < 3; ++c) y(v, c) += gauss(rng);
  return y;
}

double rms_difference(const Positions& a, const Positions& b, const VertexWeights& where) {
  double sum = 0;
  int count = 0;
  for (int v = 0; v < a.rows(); ++v)
    if (where[v] > 0) sum += (a.row(v) - b.row(v)).squaredNorm(), ++count;
  return std::sqrt(sum / std::max(count, 1));
}

using test::max_distance;

RelaxOptions implicit_options() {
  RelaxOptions o;
  o.solver = RelaxSolver::implicit_local_global;
  return o;
}

RelaxOptions volume_options() {
  RelaxOptions o;
  o.volume = 0.8;
  return o;
}

Eigen::Matrix3d some_rotation() {
  return Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -0.8, 0.5).normalized()).toRotationMatrix();
}

TEST(RefineRotation, MatchesClosestRotationFromIdentity) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(2.5 * (u(rng) + 1) / 2, Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized())
            .toRotationMatrix();
    Eigen::Matrix3d B;
    for (int i = 0; i < 9; ++i) B(i) = u(rng);
    const Eigen::Matrix3d S = B * B.transpose() + 0.05 * Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d M = R * S;
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    refine_rotation(M, q, 60);
    EXPECT_LT((q.toRotationMatrix() - closest_rotation(M)).norm(), 1e-10) << "trial " << trial;
  }
}

TEST(RefineRotation, WarmStartConvergesInFewSteps) {
  const Eigen::Matrix3d S = Eigen::Vector3d(1.0, 0.7, 0.5).asDiagonal();
  const Eigen::Matrix3d R = some_rotation();
  Eigen::Quaterniond q(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()) * R);
  const int steps = refine_rotation(R * S, q, 10);
  EXPECT_LE(steps, 5);
  EXPECT_LT((q.toRotationMatrix() - R).norm(), 1e-12);
}

TEST(Relax, RestIsAFixedPoint) {
  Mesh m = ridged_sphere(12);
  Relaxer relaxer(m.topology, m.positions);
  const VertexWeights sel = cap(m.positions, {0.6, 0.5, 0.5}, 0.8);
  for (const RelaxOptions& o : {RelaxOptions{}, implicit_options(), volume_options()}) {
    RelaxStats stats;
    const Positions out = relaxer.relax(m.positions, sel, o, &stats);
    EXPECT_GT(stats.moving_vertices, 100);
    EXPECT_LE(max_distance(out, m.positions), 1e-12);
  }
}

TEST(Relax, RigidMotionOfRestIsAFixedPoint) {
  Mesh m = ridged_sphere(12);
  Relaxer relaxer(m.topology, m.positions);
  Positions moved = (m.positions * some_rotation().transpose()).rowwise() +
                    Eigen::RowVector3d(3.0, -1.0, 2.0);
  const VertexWeights sel = cap(m.positions, {0.6, 0.5, 0.5}, 0.8);
  const double scale = bounding_box_diagonal(m.positions);
  RelaxOptions interval = {};
  interval.rotation_interval = 4;
  for (const RelaxOptions& o : {RelaxOptions{}, implicit_options(), volume_options(), interval}) {
    const Positions out = relaxer.relax(moved, sel, o);
    EXPECT_LE(max_distance(out, moved), 1e-9 * scale);
  }
}

TEST(Relax, PlanarRigidMotionIsAFixedPoint) {
  // A flat ring has a rank-2 covariance: the normal term must pin the rotation down.
  Mesh m = make_quad_grid(12, 12, 0.1);
  Relaxer relaxer(m.topology, m.positions);
  Positions moved = m.positions * some_rotation().transpose();
  const Positions out = relaxer.relax(moved, VertexWeights::Ones(m.positions.rows()), {});
  EXPECT_LE(max_distance(out, moved), 1e-9);
}

// Modelled edge loops: a planar grid with deliberately uneven spans.
Mesh uneven_grid(int size) {
  Mesh m = make_quad_grid(size, size);
  std::vector<double> xs{0.0}, ys{0.0};
  for (int i = 0; i < size; ++i) {
    xs.push_back(xs.back() + 0.5 + 0.4 * std::sin(1.3 * i) + (i % 3 == 0 ? 0.6 : 0.0));
    ys.push_back(ys.back() + 0.6 + 0.3 * std::cos(0.7 * i));
  }
  for (int j = 0; j <= size; ++j)
    for (int i = 0; i <= size; ++i) m.positions.row(j * (size + 1) + i) << xs[i], ys[j], 0.0;
  return m;
}

TEST(Relax, AlphaZeroKeepsTheModelledSpanLayout) {
  Mesh m = uneven_grid(16);
  const int n = static_cast<int>(m.positions.rows());
  VertexWeights sel = VertexWeights::Zero(n);
  for (int v = 0; v < n; ++v) sel[v] = m.topology->is_boundary_vertex(v) ? 0.0 : 1.0;
  Positions bumpy = m.positions;
  std::mt19937 rng(3);
  std::normal_distribution<double> gauss(0.0, 0.1);
  for (int v = 0; v < n; ++v)
    if (sel[v] > 0) bumpy(v, 2) = gauss(rng);
  Relaxer relaxer(m.topology, m.positions);
  RelaxOptions o;
  o.alpha = 0.0;
  o.iterations = 50;
  o.pin_border = false;
  const Positions out = relaxer.relax(bumpy, sel, o);
  EXPECT_LE((out.leftCols(2) - m.positions.leftCols(2)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(out.col(2).norm(), 0.3 * bumpy.col(2).norm());  // the bumps were smoothed

  DeltaMushOptions uniform;
  uniform.iterations = 50;
  const Positions smoothed = uniform_smooth(*m.topology, bumpy, sel, uniform);
  EXPECT_GT((smoothed.leftCols(2) - m.positions.leftCols(2)).cwiseAbs().maxCoeff(), 1e-2);
}

struct RestorationCase {
  Mesh rest;
  VertexWeights selection;
  Positions target;  // noiseless deformation
  Positions input;   // target + noise inside the selection
};

RestorationCase restoration_case() {
  RestorationCase c{ridged_sphere(20), {}, {}, {}};
  c.selection = cap(c.rest.positions, {0.3, 0.9, 0.3}, 0.7);
  c.target = twist(c.rest.positions);
  c.input = add_noise(c.target, interior(*c.rest.topology, c.selection), 0.02, 11);
  return c;
}

TEST(Relax, RestoresDetailBetterThanDeltaMush) {
  const RestorationCase c = restoration_case();
  Relaxer relaxer(c.rest.topology, c.rest.positions);
  const Positions relaxed = relaxer.relax(c.input, c.selection, {});
  DeltaMush mush(c.rest.topology, c.rest.positions, c.selection, {});
  const Positions mushed = mush.apply(c.input);
  const double before = rms_difference(c.input, c.target, c.selection);
  const double after = rms_difference(relaxed, c.target, c.selection);
  const double baseline = rms_difference(mushed, c.target, c.selection);
  std::printf("restoration rms: noisy %.5f, sculptkit %.5f (%.1fx), delta mush %.5f (%.1fx)\n",
              before, after, before / after, baseline, before / baseline);
  EXPECT_LT(after, before / 4);
  EXPECT_LT(after, 0.95 * baseline);
}

// The implicit solve converges to δ = α R δ̄ over the whole region, so it is exact for rigid
// motions (and slid spans, below) but inherits the metric of the rest under stretching; test it
// on a rigidly moved, noisy rest.
TEST(Relax, ImplicitRemovesNoiseFromARigidMotion) {
  const RestorationCase c = restoration_case();
  Relaxer relaxer(c.rest.topology, c.rest.positions);
  const Positions target = (c.rest.positions * some_rotation().transpose()).rowwise() +
                           Eigen::RowVector3d(0.5, 0.0, -1.0);
  const Positions input = add_noise(target, interior(*c.rest.topology, c.selection), 0.02, 12);
  RelaxOptions o = implicit_options();
  o.implicit_steps = 3;
  RelaxStats stats;
  const Positions relaxed = relaxer.relax(input, c.selection, o, &stats);
  const double before = rms_difference(input, target, c.selection);
  const double after = rms_difference(relaxed, target, c.selection);
  std::printf("implicit restoration rms: noisy %.5f, sculptkit %.6f\n", before, after);
  EXPECT_LT(after, before / 20);
  EXPECT_EQ(stats.factorizations, 1);
  relaxer.relax(input, c.selection, o, &stats);
  EXPECT_EQ(stats.factorizations, 0);  // same region: cached factor
  relaxer.relax(input, cap(c.rest.positions, {0.3, 0.9, 0.3}, 0.5), o, &stats);
  EXPECT_EQ(stats.factorizations, 1);  // new region: refactored
}

// The real face: rest = ICT neutral, target = the mouthSmile_L sculpt, noise on the region the
// sculpt moves (the deformation there is large and not isometric).
TEST(Relax, RestoresDetailOnTheIctFaceBetterThanDeltaMush) {
  const std::string dir = test::ict_dir();
  if (!std::filesystem::exists(dir + "/generic_neutral_mesh.obj")) GTEST_SKIP() << "no " << dir;
  const Document rest = load_document(dir + "/generic_neutral_mesh.obj");
  const Positions target = load_document(dir + "/mouthSmile_L.obj").rest;
  const Eigen::VectorXd moved = (target - rest.rest).rowwise().norm();
  VertexWeights selection(moved.size());
  for (int v = 0; v < moved.size(); ++v) selection[v] = moved[v] > 0.1 * moved.maxCoeff() ? 1.0 : 0.0;
  ASSERT_GT(selection.sum(), 1000);
  const Positions input = add_noise(target, interior(*rest.topology, selection), 0.07, 5);  // ¼ edge
  Relaxer relaxer(rest.topology, rest.rest);
  const Positions relaxed = relaxer.relax(input, selection, {});
  const Positions mushed = DeltaMush(rest.topology, rest.rest, selection, {}).apply(input);
  const double before = rms_difference(input, target, selection);
  const double after = rms_difference(relaxed, target, selection);
  const double baseline = rms_difference(mushed, target, selection);
  std::printf("ICT face rms (cm): noisy %.4f, sculptkit %.4f (%.1fx), delta mush %.4f (%.1fx)\n",
              before, after, before / after, baseline, before / baseline);
  EXPECT_LT(after, before / 3);
  EXPECT_LT(after, baseline);
}

TEST(Relax, DistanceToRestDetailDecreasesMonotonicallyWithAlpha) {
  const RestorationCase c = restoration_case();
  Relaxer relaxer(c.rest.topology, c.rest.positions);
  double previous = std::numeric_limits<double>::infinity();
  for (double alpha : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    RelaxOptions o;
    o.alpha = alpha;
    const double error = rms_difference(relaxer.relax(c.input, c.selection, o), c.target, c.selection);
    EXPECT_LT(error, previous) << "alpha " << alpha;
    previous = error;
  }
}

TEST(Relax, UnselectedVerticesAreBitForBitUnchanged) {
  const RestorationCase c = restoration_case();
  Relaxer relaxer(c.rest.topology, c.rest.positions);
  Positions input = add_noise(c.target, VertexWeights::Ones(c.target.rows()), 0.01, 5);
  for (const RelaxOptions& o : {RelaxOptions{}, implicit_options(), volume_options()}) {
    const Positions out = relaxer.relax(input, c.selection, o);
    int moved = 0;
    for (int v = 0; v < input.rows(); ++v) {
      const bool same = std::memcmp(out.row(v).data(), input.row(v).data(), 3 * sizeof(double)) == 0;
      if (c.selection[v] == 0) {
        EXPECT_TRUE(same) << "vertex " << v;
      }
      moved += !same;
    }
    EXPECT_GT(moved, 50);
  }
}

TEST(Relax, PinBorderKeepsTheSelectionBorder) {
  const RestorationCase c = restoration_case();
  Relaxer relaxer(c.rest.topology, c.rest.positions);
  RelaxStats pinned, free;
  const Positions a = relaxer.relax(c.input, c.selection, {}, &pinned);
  RelaxOptions o;
  o.pin_border = false;
  const Positions b = relaxer.relax(c.input, c.selection, o, &free);
  EXPECT_GT(pinned.pinned_border_vertices, 10);
  EXPECT_EQ(free.moving_vertices, pinned.moving_vertices + pinned.pinned_border_vertices);
  for (int v = 0; v < c.input.rows(); ++v) {
    bool border = false;
    for (int j : c.rest.topology->ring(v)) border |= c.selection[v] > 0 && c.selection[j] == 0;
    if (border) {
      EXPECT_EQ((a.row(v) - c.input.row(v)).norm(), 0.0);
    }
  }
  EXPECT_GT((a - b).norm(), 0.0);
}

TEST(Relax, PaintedWeightScalesTheStep) {
  const RestorationCase c = restoration_case();
  Relaxer relaxer(c.rest.topology, c.rest.positions);
  RelaxOptions one;
  one.iterations = 1;
  const Positions full = relaxer.relax(c.input, c.selection, one);
  const Positions half = relaxer.relax(c.input, 0.5 * c.selection, one);
  EXPECT_LT(max_distance(half - c.input, 0.5 * (full - c.input)), 1e-14);
}

// One explicit sweep against a second, independent evaluation of the formulation: per vertex an
// SVD polar rotation (closest_rotation) of C_i = Σ w (x_j − x_i)(x̄_j − x̄_i)ᵀ + λ n nᵀ̄, then
// x_i + h (δ_i − α R_i δ̄_i). Checks the blocked, vectorised refit sweep (lanes, Newton loop,
// partial last block) rather than only its fixed points.
TEST(Relax, FirstSweepMatchesAnSvdReference) {
  const Mesh m = ridged_sphere(9);
  const Topology& t = *m.topology;
  std::mt19937 rng(5);
  std::normal_distribution<double> gauss(0.0, 0.01);
  const Positions input = twist(m.positions).unaryExpr([&](double x) { return x + gauss(rng); });
  Relaxer relaxer(m.topology, m.positions);
  RelaxOptions o;
  o.iterations = 1;
  o.threads = 1;
  const VertexWeights all = VertexWeights::Ones(t.num_vertices());
  const Positions out = relaxer.relax(input, all, o);
  const auto ring_normal = [&](const Positions& x, int v) {
    const auto ring = t.ring(v);
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (size_t k = 0; k < ring.size(); ++k) {
      const Eigen::Vector3d a = (x.row(ring[k]) - x.row(v)).transpose();
      const Eigen::Vector3d b = (x.row(ring[(k + 1) % ring.size()]) - x.row(v)).transpose();
      n += a.cross(b);
    }
    return Eigen::Vector3d(n.normalized());
  };
  double worst = 0.0;
  for (int v = 0; v < t.num_vertices(); ++v) {
    const auto ring = t.ring(v);
    Eigen::Vector3d delta = Eigen::Vector3d::Zero(), rest_delta = Eigen::Vector3d::Zero();
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    double lambda = 0.0;
    for (size_t k = 0; k < ring.size(); ++k) {
      const double w = relaxer.weight(v, static_cast<int>(k));
      const Eigen::Vector3d e = (input.row(ring[k]) - input.row(v)).transpose();
      const Eigen::Vector3d rest_e = (m.positions.row(ring[k]) - m.positions.row(v)).transpose();
      delta += w * e;
      rest_delta += w * rest_e;
      C += w * e * rest_e.transpose();
      lambda += 0.5 * w * rest_e.squaredNorm();
    }
    C += lambda * ring_normal(input, v) * ring_normal(m.positions, v).transpose();
    const Eigen::Vector3d expected =
        input.row(v).transpose() + o.step * (delta - o.alpha * (closest_rotation(C) * rest_delta));
    worst = std::max(worst, (out.row(v).transpose() - expected).norm());
  }
  EXPECT_LT(worst, 1e-10);
  EXPECT_GT((out - input).norm(), 1e-3);  // the sweep did move the vertices
}

TEST(Relax, TwoThreadsGiveTheSameResultAsOne) {
  Mesh m = ridged_sphere(32);  // 6146 vertices: above the threading threshold
  Relaxer relaxer(m.topology, m.positions);
  const VertexWeights all = VertexWeights::Ones(m.positions.rows());
  const Positions input = add_noise(twist(m.positions), all, 0.01, 2);
  RelaxOptions one, two;
  one.threads = 1;
  two.threads = 2;
  EXPECT_EQ(relaxer.relax(input, all, one), relaxer.relax(input, all, two));
}

TEST(Relax, VolumeModeShrinksLessAndStillSmooths) {
  Mesh m = make_quad_sphere(12);
  const VertexWeights all = VertexWeights::Ones(m.positions.rows());
  const Positions noisy = add_noise(m.positions, all, 0.01, 9);
  Relaxer relaxer(m.topology, m.positions);
  auto shrinkage = [&](double beta) {
    RelaxOptions o;
    o.alpha = 0.0;
    o.iterations = 40;
    o.volume = beta;
    return 1.0 - relaxer.relax(noisy, all, o).rowwise().norm().mean();
  };
  // Roughness: radius minus the mean radius of the 1-ring.
  auto roughness = [&](const Positions& x) {
    const Eigen::VectorXd r = x.rowwise().norm();
    double sum = 0;
    for (int v = 0; v < x.rows(); ++v) {
      double mean = 0;
      for (int j : m.topology->ring(v)) mean += r[j] / m.topology->ring(v).size();
      sum += (r[v] - mean) * (r[v] - mean);
    }
    return std::sqrt(sum / x.rows());
  };
  const double plain = shrinkage(0.0), mixed = shrinkage(0.8), surface = shrinkage(1.0);
  std::printf("shrinkage: plain %.5f, beta 0.8 %.5f, beta 1 %.5f\n", plain, mixed, surface);
  EXPECT_LT(mixed, 0.5 * plain);
  EXPECT_LT(std::abs(surface), 0.05 * plain);
  RelaxOptions o;
  o.alpha = 0.0;
  o.iterations = 40;
  o.volume = 0.8;
  EXPECT_LT(roughness(relaxer.relax(noisy, all, o)), 0.2 * roughness(noisy));
}

// The span-recovery experiment of the issue: a 60-ring quad tube whose modelled (uneven) edge
// loops were slid to uniform spacing; relax must slide them back.
struct Tube {
  Mesh rest;
  Positions slid;
  VertexWeights selection;
};

Tube slid_tube(int rings, int around) {
  std::vector<std::vector<int>> faces;
  for (int r = 0; r + 1 < rings; ++r)
    for (int a = 0; a < around; ++a) {
      const int a1 = (a + 1) % around;
      faces.push_back({r * around + a, r * around + a1, (r + 1) * around + a1, (r + 1) * around + a});
    }
  const int n = rings * around;
  std::vector<double> z{0.0};
  for (int r = 1; r < rings; ++r) z.push_back(z.back() + 0.05 + 0.04 * std::sin(0.45 * r));
  Tube t{{std::make_shared<Topology>(n, faces), Positions(n, 3)}, Positions(n, 3), VertexWeights::Zero(n)};
  for (int r = 0; r < rings; ++r)
    for (int a = 0; a < around; ++a) {
      const double phi = 2 * std::numbers::pi * a / around;
      const double uniform_z = z.back() * r / (rings - 1);
      t.rest.positions.row(r * around + a) << std::cos(phi), std::sin(phi), z[r];
      t.slid.row(r * around + a) << std::cos(phi), std::sin(phi), uniform_z;
      t.selection[r * around + a] = (r > 0 && r + 1 < rings) ? 1.0 : 0.0;
    }
  return t;
}

double span_recovered(const Tube& t, const Positions& out) {
  return 1.0 - (out - t.rest.positions).norm() / (t.slid - t.rest.positions).norm();
}

TEST(Relax, SpanRecoveryExplicitVersusImplicit) {
  const Tube t = slid_tube(60, 16);
  Relaxer relaxer(t.rest.topology, t.rest.positions);
  RelaxOptions o;
  o.pin_border = false;
  std::vector<double> recovered;
  for (int sweeps : {20, 100, 300}) {
    o.iterations = sweeps;
    recovered.push_back(span_recovered(t, relaxer.relax(t.slid, t.selection, o)));
  }
  RelaxOptions implicit = implicit_options();
  implicit.pin_border = false;
  implicit.implicit_steps = 1;
  const double one_step = span_recovered(t, relaxer.relax(t.slid, t.selection, implicit));
  std::printf("span recovered: explicit 20/100/300 sweeps %.1f%% / %.1f%% / %.1f%%, implicit 1 step %.1f%%\n",
              100 * recovered[0], 100 * recovered[1], 100 * recovered[2], 100 * one_step);
  EXPECT_GT(recovered[0], 0.0);
  EXPECT_LT(recovered[0], recovered[1]);
  EXPECT_LT(recovered[1], recovered[2]);
  EXPECT_GT(one_step, 0.8);
  EXPECT_GT(one_step, recovered[2]);
}

TEST(Relax, DegenerateRingsStayFinite) {
  Mesh m = make_quad_grid(6, 6);
  m.positions.row(9) = m.positions.row(8);                    // zero-length edge
  for (int v : {15, 16, 17, 22, 24, 29, 30, 31}) m.positions(v, 1) = 2.0;  // collinear/flat patch
  m.positions.row(40) = m.positions.row(33);
  Relaxer relaxer(m.topology, m.positions);
  EXPECT_GT(relaxer.num_uniform_fallback_vertices(), 0);
  const VertexWeights all = VertexWeights::Ones(m.positions.rows());
  Positions input = add_noise(m.positions, all, 0.1, 4);
  input.row(20) = input.row(19);  // and a degenerate current ring
  for (const RelaxOptions& o : {RelaxOptions{}, implicit_options(), volume_options()}) {
    const Positions out = relaxer.relax(input, all, o);
    EXPECT_TRUE(out.allFinite());
  }
}

TEST(Relax, RejectsBadInput) {
  Mesh m = make_quad_grid(3, 3);
  Relaxer relaxer(m.topology, m.positions);
  const VertexWeights all = VertexWeights::Ones(m.positions.rows());
  EXPECT_THROW(relaxer.relax(m.positions.topRows(4), all, {}), Error);
  EXPECT_THROW(relaxer.relax(m.positions, VertexWeights::Ones(3), {}), Error);
  Positions bad = m.positions;
  bad(2, 1) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(relaxer.relax(bad, all, {}), Error);
  RelaxOptions o;
  o.alpha = 1.5;
  EXPECT_THROW(relaxer.relax(m.positions, all, o), Error);
  EXPECT_THROW(Relaxer(m.topology, m.positions.topRows(3)), Error);
}

}  // namespace
}  // namespace sk
