#include "core/tools/transfer/transfer.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "core/base/error.h"
#include "core/io/io.h"
#include "tests/support/test_support.h"
#include "core/mesh/primitives.h"
#include "tests/support/test_meshes.h"
#include "core/samples/procedural_arm.h"

namespace sk {
namespace {

// ---------- shapes ----------

Eigen::Matrix3d rotation(double degrees, Eigen::Vector3d axis) {
  return Eigen::AngleAxisd(degrees * M_PI / 180.0, axis.normalized()).toRotationMatrix();
}

using test::jitter;

// A bulge of height `height` along +z around `centre` (Gaussian falloff, exactly zero beyond 2σ),
// so the vertices far from the centre are static.
Positions bulge(const Positions& x, Eigen::RowVector3d centre, double sigma, double height) {
  Positions y = x;
  for (int i = 0; i < y.rows(); ++i) {
    const double r = (x.row(i) - centre).norm();
    if (r < 2 * sigma) y(i, 2) += height * std::exp(-r * r / (sigma * sigma));
  }
  return y;
}

// Twist about z plus a bend: moves every vertex, non-linear, not rigid.
Positions twist(const Positions& x, double amount) {
  Positions y = x;
  for (int i = 0; i < y.rows(); ++i) {
    const double angle = amount * x(i, 2);
    const double c = std::cos(angle), s = std::sin(angle);
    y(i, 0) = c * x(i, 0) - s * x(i, 1) + 0.2 * amount * x(i, 2) * x(i, 2);
    y(i, 1) = s * x(i, 0) + c * x(i, 1);
  }
  return y;
}

Mesh triangulated(const Mesh& quads) {
  std::vector<std::vector<int>> faces;
  for (int f = 0; f < quads.topology->num_faces(); ++f) {
    auto v = quads.topology->face(f);
    faces.push_back({v[0], v[1], v[2]});
    faces.push_back({v[0], v[2], v[3]});
  }
  return {std::make_shared<Topology>(quads.topology->num_vertices(), faces), quads.positions};
}

Positions transformed(const Positions& x, const Eigen::Matrix3d& Q, Eigen::RowVector3d t) {
  return Positions((x * Q.transpose()).rowwise() + t);
}

Positions centred(const Positions& x) { return Positions(x.rowwise() - x.colwise().mean()); }

using test::max_distance;

Positions transfer_one(const TransferTarget& target, const Positions& source_rest,
                       const Positions& sculpt, const TransferOptions& options = {}) {
  const Positions* sculpts[] = {&sculpt};
  TransferResult result = transfer_sculpts(target, source_rest, sculpts, options);
  EXPECT_EQ(result.sculpts.size(), 1u);
  EXPECT_TRUE(result.sculpts[0].allFinite());
  return result.sculpts[0];
}

// Source: a jittered quad sphere; target: a differently shaped, rotated, moved character.
struct Pair {
  Mesh source;
  Positions target_rest;
};

Pair make_pair(int n = 8) {
  Mesh sphere = make_quad_sphere(n, 1.0);
  Pair p{{sphere.topology, jitter(sphere.positions, 0.01, 1)}, {}};
  Positions stretched = p.source.positions;
  for (int i = 0; i < stretched.rows(); ++i) {
    stretched(i, 0) *= 1.6 + 0.3 * stretched(i, 2);
    stretched(i, 1) *= 0.8;
  }
  p.target_rest = transformed(jitter(stretched, 0.01, 2), rotation(70, {1, 2, 0.5}), {3, -1, 2});
  return p;
}

// ---------- identity, self, equivariance ----------

TEST(Transfer, RestSculptGivesTargetRest) {
  const Pair p = make_pair();
  const TransferTarget target = precompute_transfer_target(p.source.topology, p.target_rest);
  const double diag = bounding_box_diagonal(p.target_rest);
  for (auto method : {TransferMethod::pixar, TransferMethod::sp04}) {
    TransferOptions options;
    options.method = method;
    // The static rule returns the rest bit for bit …
    EXPECT_EQ(max_distance(transfer_one(target, p.source.positions, p.source.positions, options),
                           p.target_rest),
              0.0);
    // … and without it (nothing counts as static) the solve itself reproduces the rest.
    options.static_tolerance = -1;
    EXPECT_LE(max_distance(transfer_one(target, p.source.positions, p.source.positions, options),
                           p.target_rest),
              1e-9 * diag);
  }
}

TEST(Transfer, SelfTransferIsExactOnTriangles) {
  const Mesh sphere = make_quad_sphere(8);
  const Mesh tri = triangulated({sphere.topology, jitter(sphere.positions, 0.01, 3)});
  const TransferTarget target = precompute_transfer_target(tri.topology, tri.positions);
  const double diag = bounding_box_diagonal(tri.positions);
  for (const Positions& sculpt : {twist(tri.positions, 1.2), bulge(tri.positions, {0, 0, 1}, 0.5, 0.4)}) {
    const Positions out = transfer_one(target, tri.positions, sculpt);
    EXPECT_LE(max_distance(out, sculpt), 1e-9 * diag);
  }
}

// Face f's edge vectors plus the √area·n column, computed independently of core/transfer.
Eigen::Matrix3Xd augmented_edges(const Topology& topo, const Positions& p, int f) {
  const int n = topo.face_size(f);
  Eigen::Matrix3Xd a(3, n + 1);
  a.leftCols(n) = face_edge_vectors(topo, p, f);
  const Eigen::Vector3d area = face_vector_area(topo, p, f);
  a.col(n) = area / std::sqrt(area.norm());
  return a;
}

// Σ_f ‖dX_f − F̄_f dX̄_f‖² of a candidate X, with F̄ fitted independently (QR least squares).
double fit_energy(const Topology& topo, const Positions& rest, const Positions& sculpt,
                  const Positions& x) {
  double energy = 0;
  for (int f = 0; f < topo.num_faces(); ++f) {
    const int n = topo.face_size(f);
    auto augmented = [&](const Positions& p) { return augmented_edges(topo, p, f); };
    const Eigen::Matrix3Xd a = augmented(rest), b = augmented(sculpt);
    const Eigen::Matrix3d F = a.transpose().colPivHouseholderQr().solve(b.transpose()).transpose();
    energy += (face_edge_vectors(topo, x, f) - F * a.leftCols(n)).squaredNorm();
  }
  return energy;
}

// On quads the per-face fits are not exactly integrable: the result is the least-squares optimum,
// so its energy is at most the sculpt's own, and it stays close to the sculpt.
TEST(Transfer, SelfTransferOnQuadsIsOptimalAndClose) {
  const Pair p = make_pair();
  const TransferTarget target = precompute_transfer_target(p.source.topology, p.source.positions);
  const Positions sculpt = twist(p.source.positions, 1.2);
  const Positions out = transfer_one(target, p.source.positions, sculpt);
  const Topology& topo = *p.source.topology;
  const double e_out = fit_energy(topo, p.source.positions, sculpt, out);
  const double e_sculpt = fit_energy(topo, p.source.positions, sculpt, sculpt);
  EXPECT_LE(e_out, e_sculpt * (1 + 1e-9));
  EXPECT_GT(e_sculpt, 0);
  // Distance bounded by the fit residual: RMS error per vertex below the RMS residual per edge ×4.
  const double rms = std::sqrt((out - sculpt).squaredNorm() / out.rows());
  const double residual_rms = std::sqrt(e_sculpt / topo.face_vertices().size());
  EXPECT_LE(rms, 4 * residual_rms);
  EXPECT_LE(rms, 1e-2 * bounding_box_diagonal(sculpt));
}

TEST(Transfer, PixarIsRigidlyEquivariantAndSp04IsNot) {
  const Pair p = make_pair();
  const Positions sculpt = twist(bulge(p.source.positions, {1, 0, 0}, 0.6, 0.3), 0.8);
  const Eigen::Matrix3d Q = rotation(100, {0.3, -1, 0.7});
  const Eigen::RowVector3d shift(5, 1, -2);
  const TransferTarget target = precompute_transfer_target(p.source.topology, p.target_rest);
  const TransferTarget moved =
      precompute_transfer_target(p.source.topology, transformed(p.target_rest, Q, shift));
  const double diag = bounding_box_diagonal(p.target_rest);
  double errors[2];
  for (auto method : {TransferMethod::pixar, TransferMethod::sp04}) {
    TransferOptions options;
    options.method = method;
    const Positions a = transfer_one(target, p.source.positions, sculpt, options);
    const Positions b = transfer_one(moved, p.source.positions, sculpt, options);
    errors[int(method)] = max_distance(centred(b), centred(transformed(a, Q, {0, 0, 0})));
  }
  EXPECT_LE(errors[0], 1e-8 * diag);
  EXPECT_GE(errors[1], 1e-2 * diag) << "sp04 ignores the target orientation";
}

// ---------- translation rule ----------

// Three separate spheres: A is partly sculpted, B is only translated, C is untouched.
TEST(Transfer, TranslationRulePerComponent) {
  const Mesh sphere = make_quad_sphere(6);
  const int n = sphere.topology->num_vertices();
  std::vector<std::vector<int>> faces;
  Positions rest(3 * n, 3);
  for (int part = 0; part < 3; ++part) {
    for (auto& face : test::faces_of(*sphere.topology, part * n)) faces.push_back(std::move(face));
    rest.middleRows(part * n, n) =
        jitter(sphere.positions, 0.01, 10 + part).rowwise() + Eigen::RowVector3d(3.0 * part, 0, 0);
  }
  auto topo = std::make_shared<Topology>(3 * n, faces);
  Positions sculpt = rest;
  sculpt.topRows(n) = bulge(rest.topRows(n), {0, 0, 1}, 0.5, 0.3);
  const Eigen::RowVector3d t(0.1, 0.2, 0.3);
  sculpt.middleRows(n, n).rowwise() += t;

  const Eigen::Matrix3d Q = rotation(90, {0, 1, 0});
  const Positions target_rest = transformed(rest, 1.5 * Q, {1, 2, 3});
  const TransferTarget target = precompute_transfer_target(topo, target_rest);
  ASSERT_EQ(target.num_components(), 3);
  const double tol = 1e-9 * bounding_box_diagonal(target_rest);
  for (auto method : {TransferMethod::pixar, TransferMethod::sp04}) {
    TransferOptions options;
    options.method = method;
    const Positions out = transfer_one(target, rest, sculpt, options);
    // C: bit for bit.
    EXPECT_EQ(max_distance(out.bottomRows(n), target_rest.bottomRows(n)), 0.0);
    // B: moved rigidly by the rotated displacement (pixar) or the raw one (sp04).
    const Eigen::RowVector3d expected = method == TransferMethod::pixar
                                            ? Eigen::RowVector3d((Q * t.transpose()).transpose())
                                            : t;
    const Positions b_rest = target_rest.middleRows(n, n);
    EXPECT_LE(max_distance(out.middleRows(n, n), Positions(b_rest.rowwise() + expected)), tol);
    if (method == TransferMethod::sp04) continue;  // sp04 bends A about the wrong axis
    // A: the static vertices (more than 2σ from the bulge) keep their rest position exactly.
    Eigen::RowVector3d mean_static = Eigen::RowVector3d::Zero();
    double worst_static = 0, moved = 0;
    int num_static = 0;
    for (int v = 0; v < n; ++v) {
      const double dist = (out.row(v) - target_rest.row(v)).norm();
      if ((sculpt.row(v) - rest.row(v)).norm() == 0) {
        mean_static += out.row(v) - target_rest.row(v);
        worst_static = std::max(worst_static, dist);
        ++num_static;
      } else {
        moved = std::max(moved, dist);
      }
    }
    ASSERT_GT(num_static, n / 2);
    EXPECT_EQ(worst_static, 0.0);
    EXPECT_EQ(mean_static.norm(), 0.0);
    // Without holding them (shared factor only) they keep their rest on average, nearly each.
    options.hold_static_vertices = false;
    const Positions shared = transfer_one(target, rest, sculpt, options);
    mean_static.setZero();
    worst_static = 0;
    for (int v = 0; v < n; ++v)
      if ((sculpt.row(v) - rest.row(v)).norm() == 0) {
        mean_static += shared.row(v) - target_rest.row(v);
        worst_static = std::max(worst_static, (shared.row(v) - target_rest.row(v)).norm());
      }
    EXPECT_LE((mean_static / num_static).norm(), tol);
    EXPECT_GT(worst_static, 0.0);
    EXPECT_LE(worst_static, 0.05 * moved);
    EXPECT_EQ(max_distance(shared.bottomRows(n), target_rest.bottomRows(n)), 0.0);
    EXPECT_GT(moved, 0.3);  // the bulge arrived (height 0.3 × scale 1.5, less LS smoothing)
  }
}

// ---------- independent normal-equation check ----------

// Mixed polygons (quads, two triangles and a hexagon), bumped out of the plane and jittered.
Mesh mixed_patch() {
  const Mesh patch = test::make_planar_mixed_patch();
  Positions x = patch.positions;
  for (int i = 0; i < x.rows(); ++i) x(i, 2) = 0.3 * std::sin(x(i, 0)) * std::cos(0.7 * x(i, 1));
  return {patch.topology, jitter(x, 0.05, 4)};
}

Eigen::Matrix3d kabsch(const Eigen::Matrix3d& H) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

// Dense reference: min ‖A u − g‖ over displacements u (one row per polygon edge), with the
// vertices in `fixed` held at u = 0 (their columns removed).
Eigen::MatrixXd dense_displacements(const Topology& topo, const Positions& source_rest,
                                    const Positions& sculpt, const Positions& target_rest,
                                    TransferMethod method, const std::vector<char>& fixed) {
  const int nv = topo.num_vertices();
  const int rows = static_cast<int>(topo.face_vertices().size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(rows, nv), g(rows, 3);
  int r = 0;
  for (int f = 0; f < topo.num_faces(); ++f) {
    const int n = topo.face_size(f);
    auto augmented = [&](const Positions& p) { return augmented_edges(topo, p, f); };
    const Eigen::Matrix3Xd src = augmented(source_rest), pose = augmented(sculpt),
                           tgt = augmented(target_rest);
    const Eigen::Matrix3d Fbar =
        src.transpose().colPivHouseholderQr().solve(pose.transpose()).transpose();
    const Eigen::Matrix3d R =
        method == TransferMethod::pixar ? kabsch(tgt * src.transpose()) : Eigen::Matrix3d::Identity();
    const Eigen::Matrix3Xd wanted = R * Fbar * R.transpose() * tgt.leftCols(n);
    auto fv = topo.face(f);
    for (int k = 0; k < n; ++k, ++r) {
      A(r, fv[(k + 1) % n]) += 1;
      A(r, fv[k]) -= 1;
      g.row(r) = (wanted.col(k) - tgt.col(k)).transpose();
    }
  }
  for (int v = 0; v < nv; ++v)
    if (fixed[v]) A.col(v).setZero();
  Eigen::MatrixXd u = A.completeOrthogonalDecomposition().solve(g);
  for (int v = 0; v < nv; ++v)
    if (fixed[v]) u.row(v).setZero();
  return u;
}

TEST(Transfer, MatchesDenseLeastSquares) {
  const Mesh source = mixed_patch();
  const Topology& topo = *source.topology;
  const Positions target_rest =
      transformed(jitter(source.positions * 1.3, 0.08, 5), rotation(60, {1, 1, 0}), {0, 0, 1});
  const TransferTarget target = precompute_transfer_target(source.topology, target_rest);
  const double tol = 1e-9 * bounding_box_diagonal(target_rest);
  const int nv = topo.num_vertices();
  // Every vertex moves: shared factor, compared up to translation.
  const Positions everywhere = twist(bulge(source.positions, {2, 1.5, 0}, 1.0, 0.8), 0.5);
  // A local bump: the static vertices are held, so no alignment is needed.
  const Positions local = bulge(source.positions, {1, 1, 0}, 0.8, 0.6);
  std::vector<char> none(nv, 0), is_static(nv, 0);
  for (int v = 0; v < nv; ++v) is_static[v] = local.row(v) == source.positions.row(v);
  ASSERT_GT(std::count(is_static.begin(), is_static.end(), 1), 3);
  ASSERT_LT(std::count(is_static.begin(), is_static.end(), 1), nv - 3);
  for (auto method : {TransferMethod::pixar, TransferMethod::sp04}) {
    TransferOptions options;
    options.method = method;
    const Positions out = transfer_one(target, source.positions, everywhere, options);
    const Positions expected =
        target_rest + dense_displacements(topo, source.positions, everywhere, target_rest, method, none);
    EXPECT_LE(max_distance(centred(out), centred(expected)), tol) << transfer_method_name(method);
    const Positions out_local = transfer_one(target, source.positions, local, options);
    const Positions expected_local =
        target_rest + dense_displacements(topo, source.positions, local, target_rest, method, is_static);
    EXPECT_LE(max_distance(out_local, expected_local), tol) << transfer_method_name(method);
  }
}

// ---------- robustness, batching, mask, progress ----------

TEST(Transfer, DegenerateFacesAreCountedAndNeverNaN) {
  Pair p = make_pair(6);
  const Topology& topo = *p.source.topology;
  // Collapse target face 10 to a point and flatten source face 40 to a segment.
  Positions target_rest = p.target_rest;
  for (int v : topo.face(10)) target_rest.row(v) = p.target_rest.row(topo.face(10)[0]);
  Positions source_rest = p.source.positions;
  auto f40 = topo.face(40);
  source_rest.row(f40[2]) = source_rest.row(f40[1]);
  source_rest.row(f40[3]) = source_rest.row(f40[0]);
  const TransferTarget target = precompute_transfer_target(p.source.topology, target_rest);
  EXPECT_EQ(target.num_degenerate_faces(), 1);
  const Positions sculpt = twist(source_rest, 0.7);
  const Positions* sculpts[] = {&sculpt};
  const TransferResult result = transfer_sculpts(target, source_rest, sculpts);
  EXPECT_EQ(result.degenerate_target_faces, 1);
  EXPECT_EQ(result.degenerate_source_faces, 1);
  ASSERT_EQ(result.sculpts.size(), 1u);
  EXPECT_TRUE(result.sculpts[0].allFinite());
}

TEST(Transfer, BlocksGiveTheSameAnswerAsOneCall) {
  const Pair p = make_pair(6);
  const TransferTarget target = precompute_transfer_target(p.source.topology, p.target_rest);
  std::vector<Positions> sculpts;
  for (int i = 0; i < 5; ++i) sculpts.push_back(twist(p.source.positions, 0.2 * (i + 1)));
  std::vector<const Positions*> pointers;
  for (auto& s : sculpts) pointers.push_back(&s);
  TransferOptions one_block, blocks_of_two;
  blocks_of_two.sculpts_per_solve = 2;
  blocks_of_two.threads = 1;
  const auto a = transfer_sculpts(target, p.source.positions, pointers, one_block);
  const auto b = transfer_sculpts(target, p.source.positions, pointers, blocks_of_two);
  ASSERT_EQ(a.sculpts.size(), 5u);
  ASSERT_EQ(b.sculpts.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_LE(max_distance(a.sculpts[i], b.sculpts[i]), 1e-12);
    EXPECT_LE(max_distance(a.sculpts[i], transfer_one(target, p.source.positions, sculpts[i])), 1e-12);
  }
}

TEST(Transfer, MaskBlendsWithTargetRest) {
  const Pair p = make_pair(6);
  const TransferTarget target = precompute_transfer_target(p.source.topology, p.target_rest);
  const Positions sculpt = twist(p.source.positions, 1.0);
  const Positions full = transfer_one(target, p.source.positions, sculpt);
  TransferOptions options;
  options.mask = Eigen::VectorXd::Constant(p.target_rest.rows(), 0.5);
  options.mask.head(100).setZero();
  const Positions masked = transfer_one(target, p.source.positions, sculpt, options);
  EXPECT_EQ(max_distance(masked.topRows(100), p.target_rest.topRows(100)), 0.0);
  const int rest_rows = static_cast<int>(p.target_rest.rows()) - 100;
  const Positions halfway = 0.5 * (full.bottomRows(rest_rows) + p.target_rest.bottomRows(rest_rows));
  EXPECT_LE(max_distance(masked.bottomRows(rest_rows), halfway), 1e-12);
  options.mask.resize(3);
  const Positions* sculpts[] = {&sculpt};
  EXPECT_THROW(transfer_sculpts(target, p.source.positions, sculpts, options), Error);
}

TEST(Transfer, ProgressIsMonotoneAndCanCancel) {
  const Pair p = make_pair(5);
  const TransferTarget target = precompute_transfer_target(p.source.topology, p.target_rest);
  std::vector<Positions> sculpts(6, twist(p.source.positions, 0.5));
  std::vector<const Positions*> pointers;
  for (auto& s : sculpts) pointers.push_back(&s);
  TransferOptions options;
  options.sculpts_per_solve = 2;
  std::vector<double> seen;
  auto all = transfer_sculpts(target, p.source.positions, pointers, options, [&](double f) {
    seen.push_back(f);
    return true;
  });
  EXPECT_FALSE(all.cancelled);
  EXPECT_EQ(all.sculpts.size(), 6u);
  ASSERT_FALSE(seen.empty());
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
  int calls = 0;
  auto cancelled = transfer_sculpts(target, p.source.positions, pointers, options,
                                    [&](double) { return ++calls < 5; });
  EXPECT_TRUE(cancelled.cancelled);
  // Calls: assembled 1, 2; placed 1, 2; assembling 3 is refused → only the first block returns.
  EXPECT_EQ(cancelled.sculpts.size(), 2u);
}

TEST(Transfer, SizeMismatchesAndConnectivityAreClearErrors) {
  const Pair p = make_pair(4);
  const TransferTarget target = precompute_transfer_target(p.source.topology, p.target_rest);
  const Positions small = p.source.positions.topRows(10);
  const Positions* sculpts[] = {&small};
  EXPECT_THROW(transfer_sculpts(target, p.source.positions, sculpts), Error);
  EXPECT_THROW(precompute_transfer_target(p.source.topology, small, "tgt.obj"), Error);

  const Mesh other = make_quad_sphere(5);
  try {
    check_same_connectivity(*p.source.topology, "src.obj", *other.topology, "tgt.obj");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("src.obj"), std::string::npos) << what;
    EXPECT_NE(what.find("tgt.obj"), std::string::npos) << what;
    EXPECT_NE(what.find(std::to_string(p.source.topology->num_vertices()) + " vertices"), std::string::npos) << what;
    EXPECT_NE(what.find(std::to_string(other.topology->num_faces()) + " faces"), std::string::npos) << what;
    EXPECT_NE(what.find("first differing face"), std::string::npos) << what;
  }
  EXPECT_NO_THROW(check_same_connectivity(*p.source.topology, "a", *p.source.topology, "b"));
  EXPECT_EQ(parse_transfer_method("sp04", "x"), TransferMethod::sp04);
  EXPECT_THROW(parse_transfer_method("arap", "--method"), Error);
}

}  // namespace
}  // namespace sk

namespace sk {
namespace {

// The talk's Figure 2: a source arm along X bent 90° at the elbow, transferred to a thicker arm
// lying along Z; the target's own LBS bend is the reference. pixar rotates the bend into the
// target's frame; sp04 applies the source-frame bend and goes wrong.
TEST(Transfer, BentArmOntoThickerRotatedArm) {
  ArmParams source_params;
  source_params.rings = 60;
  source_params.segments = 24;
  ArmParams target_params = source_params;
  target_params.thickness = 1.5;
  target_params.orientation = rotation(90, {0, 1, 0});
  target_params.origin = {10, 0, 5};
  const Arm source = make_arm(source_params), target_arm = make_arm(target_params);
  const Positions bent = pose_arm(source, 90, 0);
  const Positions reference = pose_arm(target_arm, 90, 0);
  const TransferTarget target = precompute_transfer_target(target_arm.rest.topology, target_arm.rest.positions);
  const double diag = bounding_box_diagonal(target_arm.rest.positions);
  double rms[2];
  for (auto method : {TransferMethod::pixar, TransferMethod::sp04}) {
    TransferOptions options;
    options.method = method;
    const Positions out = transfer_one(target, source.rest.positions, bent, options);
    rms[int(method)] = std::sqrt((out - reference).squaredNorm() / out.rows()) / diag;
  }
  RecordProperty("pixar_rms_relative", std::to_string(rms[0]));
  RecordProperty("sp04_rms_relative", std::to_string(rms[1]));
  std::printf("arm: relative RMS to the target's own LBS bend: pixar %.3g, sp04 %.3g\n", rms[0], rms[1]);
  // Measured: pixar 0.0020, sp04 0.227 (≈ 110×).
  EXPECT_LE(rms[0], 0.005);
  EXPECT_GE(rms[1], 30 * rms[0]);
}

}  // namespace
}  // namespace sk

// ---------- real data: ICT FaceKit ----------

namespace sk {
namespace {

std::string fs_name(const std::string& path) { return std::filesystem::path(path).stem().string(); }

struct Ict {
  Document neutral;
  std::vector<Document> expressions;
  Positions identity;  // neutral + a combination of identity000–003
};

const Ict& ict() {
  static const Ict data = [] {
    const std::string dir = test::ict_dir();
    Ict d{load_document(dir + "/generic_neutral_mesh.obj"), {}, {}};
    for (const char* name : {"jawOpen", "mouthSmile_L", "mouthSmile_R", "eyeBlink_L", "eyeBlink_R",
                             "browInnerUp_L", "browDown_R", "cheekPuff_L", "mouthFunnel",
                             "mouthPucker", "noseSneer_L"})
      d.expressions.push_back(load_document(dir + "/" + name + ".obj"));
    d.identity = d.neutral.rest;
    const double weights[] = {0.8, -0.6, 0.5, 0.7};
    for (int i = 0; i < 4; ++i) {
      const Document id = load_document(dir + "/identity00" + std::to_string(i) + ".obj");
      d.identity += weights[i] * (id.rest - d.neutral.rest);
    }
    return d;
  }();
  return data;
}

TEST(TransferIct, ExpressionsOntoNewIdentityAlsoRotated) {
  const Ict& d = ict();
  const Topology& topo = *d.neutral.topology;
  std::vector<const Positions*> sculpts;
  for (const auto& e : d.expressions) {
    check_same_connectivity(*e.topology, e.path, topo, d.neutral.path);
    sculpts.push_back(&e.rest);
  }
  const Eigen::Matrix3d Q = rotation(90, {0, 1, 0}) * rotation(30, {1, 0, 0});
  const Eigen::RowVector3d shift(40, -10, 5);
  const Positions rotated_rest = transformed(d.identity, Q, shift);
  const TransferTarget upright = precompute_transfer_target(d.neutral.topology, d.identity);
  const TransferTarget rotated = precompute_transfer_target(d.neutral.topology, rotated_rest);
  const TransferResult a = transfer_sculpts(upright, d.neutral.rest, sculpts);
  const TransferResult b = transfer_sculpts(rotated, d.neutral.rest, sculpts);
  ASSERT_EQ(a.sculpts.size(), sculpts.size());
  ASSERT_EQ(b.sculpts.size(), sculpts.size());
  EXPECT_EQ(a.degenerate_target_faces, 0);
  const double diag = bounding_box_diagonal(d.identity);
  for (size_t s = 0; s < sculpts.size(); ++s) {
    const std::string name = d.expressions[s].path;
    ASSERT_TRUE(a.sculpts[s].allFinite()) << name;
    ASSERT_TRUE(b.sculpts[s].allFinite()) << name;
    // Rotating the target rotates the result.
    EXPECT_LE(max_distance(b.sculpts[s], transformed(a.sculpts[s], Q, shift)), 1e-8 * diag) << name;
    // Parts the expression does not touch (eyeballs, teeth, …) are the target rest, bit for bit;
    // every expression leaves some part untouched.
    std::vector<char> touched(topo.num_components(), 0);
    for (int v = 0; v < topo.num_vertices(); ++v)
      if (sculpts[s]->row(v) != d.neutral.rest.row(v)) touched[topo.component()[v]] = 1;
    int untouched_parts = 0;
    for (int c = 0; c < topo.num_components(); ++c) untouched_parts += !touched[c];
    EXPECT_GT(untouched_parts, 0) << name;
    double moved = 0, static_drift = 0, source_moved = 0;
    for (int v = 0; v < topo.num_vertices(); ++v) {
      const double dist = (a.sculpts[s].row(v) - d.identity.row(v)).norm();
      const double source_dist = (sculpts[s]->row(v) - d.neutral.rest.row(v)).norm();
      source_moved = std::max(source_moved, source_dist);
      if (!touched[topo.component()[v]]) {
        ASSERT_EQ(a.sculpts[s].row(v), d.identity.row(v)) << name << " vertex " << v;
      } else if (source_dist == 0) {
        static_drift = std::max(static_drift, dist);
      } else {
        moved = std::max(moved, dist);
      }
    }
    std::printf("%-16s source max %.3f, target max %.3f, static drift %.2e\n",
                fs_name(name).c_str(), source_moved, moved, static_drift);
    // The expression arrives with a similar size on a similar face, and the vertices it does not
    // move stay exactly at the target rest.
    EXPECT_GT(moved, 0.5 * source_moved) << name;
    EXPECT_LT(moved, 2.0 * source_moved) << name;
    EXPECT_EQ(static_drift, 0.0) << name;
  }
}

// The default rule against an independent exact restricted solve: with d the shared-factor
// result's displacement, K d = r off the pinned rows (K kills the per-part shift), and r sums to
// zero over each part (r = Dᵀg), which gives the pinned rows. The held result must solve
// K_MM u_M = r_M on the moved vertices M and be the target rest elsewhere.
TEST(TransferIct, HeldVerticesMatchTheExactRestrictedSolve) {
  const Ict& d = ict();
  const Positions mix = d.neutral.rest + 0.7 * (d.expressions[0].rest - d.neutral.rest) +
                        0.4 * (d.expressions[3].rest - d.neutral.rest);
  const Positions half_jaw = d.neutral.rest + 0.5 * (d.expressions[0].rest - d.neutral.rest);
  // Two sculpts share jawOpen's moved set, the mix has another: both paths of the grouping.
  const Positions* sculpts[] = {&d.expressions[0].rest, &mix, &half_jaw};
  const TransferTarget target = precompute_transfer_target(d.neutral.topology, d.identity);
  TransferOptions shared;
  shared.hold_static_vertices = false;
  TransferOptions held;
  held.sculpts_per_solve = 2;
  const TransferResult a = transfer_sculpts(target, d.neutral.rest, sculpts, shared);
  const TransferResult b = transfer_sculpts(target, d.neutral.rest, sculpts, held);
  const Eigen::SparseMatrix<double> K = target.laplacian().selfadjointView<Eigen::Lower>();
  const double tolerance = TransferOptions{}.static_tolerance * bounding_box_diagonal(d.neutral.rest);
  const auto pinned = target.pinned_vertices();
  const Topology& topo = *d.neutral.topology;
  ASSERT_EQ(target.num_degenerate_faces(), 0);  // the weighted parts are the topology's
  ASSERT_EQ(target.num_components(), topo.num_components());
  for (size_t s = 0; s < std::size(sculpts); ++s) {
    // M: the moved vertices of parts the sculpt moves only partly (wholly moved parts follow
    // the translation rule instead).
    std::vector<char> is_moved(K.rows());
    std::vector<int> num_moved(topo.num_components(), 0), size(topo.num_components(), 0);
    for (int v = 0; v < K.rows(); ++v) {
      is_moved[v] = (sculpts[s]->row(v) - d.neutral.rest.row(v)).norm() > tolerance;
      num_moved[topo.component()[v]] += is_moved[v];
      ++size[topo.component()[v]];
    }
    std::vector<int> moved, index(K.rows(), -1);
    for (int v = 0; v < K.rows(); ++v)
      if (is_moved[v] && num_moved[topo.component()[v]] < size[topo.component()[v]]) {
        index[v] = static_cast<int>(moved.size());
        moved.push_back(v);
      }
    ASSERT_GT(moved.size(), 1000u);
    Eigen::MatrixXd r = K * (a.sculpts[s] - d.identity);
    for (int p : pinned) {
      r.row(p).setZero();
      for (int v = 0; v < K.rows(); ++v)
        if (v != p && topo.component()[v] == topo.component()[p]) r.row(p) -= r.row(v);
    }
    std::vector<Eigen::Triplet<double>> entries;
    for (int j : moved)
      for (Eigen::SparseMatrix<double>::InnerIterator it(K, j); it; ++it)
        if (index[it.row()] >= 0) entries.emplace_back(index[it.row()], index[j], it.value());
    Eigen::SparseMatrix<double> K_MM(static_cast<int>(moved.size()), static_cast<int>(moved.size()));
    K_MM.setFromTriplets(entries.begin(), entries.end());
    Eigen::MatrixXd r_M(moved.size(), 3);
    for (size_t i = 0; i < moved.size(); ++i) r_M.row(i) = r.row(moved[i]);
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(K_MM);
    ASSERT_EQ(ldlt.info(), Eigen::Success);
    const Eigen::MatrixXd exact = ldlt.solve(r_M);
    double error = 0;
    for (size_t i = 0; i < moved.size(); ++i)
      error = std::max(error, (b.sculpts[s].row(moved[i]) - d.identity.row(moved[i]) - exact.row(i)).norm());
    EXPECT_LE(error, 1e-9 * exact.rowwise().norm().maxCoeff()) << "sculpt " << s;
    for (int v = 0; v < K.rows(); ++v)
      if (!is_moved[v]) {
        ASSERT_EQ(b.sculpts[s].row(v), d.identity.row(v)) << "sculpt " << s << " vertex " << v;
      }
  }
}

}  // namespace
}  // namespace sk
