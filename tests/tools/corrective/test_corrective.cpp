// The corrective inversion on random blends (exact recovery where invertible, exactly zero where
// the fix does not move, the regularised path where singular) and its storage as an appended
// morph target with the pose in the mesh extras, read back from the written file.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/base/error.h"
#include "core/io/gltf/source.h"
#include "core/io/io.h"
#include "core/mesh/primitives.h"
#include "core/tools/corrective/corrective.h"
#include "tests/support/skinned_tube.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

struct Blends {
  Mesh mesh = make_quad_grid(12, 12, 0.1);
  std::vector<BlendedMatrix> blended;
  Positions delta;

  // Random well-conditioned blends (I + A, |a_ij| ≤ 0.2 so σ_min ≥ 0.4); a known delta on the vertices with x < 0.6.
  Blends() {
    std::mt19937 rng(28);
    std::uniform_real_distribution<double> u(-1, 1);
    const int n = static_cast<int>(mesh.positions.rows());
    delta = Positions::Zero(n, 3);
    for (int v = 0; v < n; ++v) {
      Eigen::Matrix3d a;
      for (int k = 0; k < 9; ++k) a(k / 3, k % 3) = 0.2 * u(rng);
      blended.push_back({Eigen::Matrix3d::Identity() + a, Eigen::Vector3d(u(rng), u(rng), u(rng))});
      if (mesh.positions(v, 0) < 0.6) delta.row(v) = Eigen::RowVector3d(u(rng), u(rng), u(rng)) * 0.05;
    }
  }
  Positions posed(const Positions& d) const {
    Positions out(d.rows(), 3);
    for (int v = 0; v < d.rows(); ++v) out.row(v) = apply_blend(blended[v], (mesh.positions.row(v) + d.row(v)).transpose()).transpose();
    return out;
  }
};

TEST(Corrective, InvertsEveryInvertibleBlendAndLeavesUnmovedVerticesAtZero) {
  const Blends b;
  CorrectiveStats stats;
  const Positions d = invert_skinning(*b.mesh.topology, b.blended, b.mesh.positions, b.posed(Positions::Zero(b.delta.rows(), 3)),
                                      b.posed(b.delta), {}, &stats);
  EXPECT_EQ(stats.regularised, 0);
  EXPECT_EQ(stats.moved, (b.delta.rowwise().squaredNorm().array() > 0).count());
  EXPECT_LT((d - b.delta).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(stats.max_residual, 1e-12);
  for (int v = 0; v < d.rows(); ++v)
    if (b.delta.row(v).isZero(0)) {
      EXPECT_TRUE(d.row(v).isZero(0)) << v;
    }
}

TEST(Corrective, ASingularBlendTakesTheSmoothLeastSquares) {
  Blends b;
  const int v = 3 * 13 + 4;  // inside the moved region
  ASSERT_FALSE(b.delta.row(v).isZero(0));
  // The candy wrapper: ½(I + R(180° about x)) keeps only the x axis.
  b.blended[v].linear = Eigen::Vector3d(1, 0, 0).asDiagonal();
  const Positions fixed = b.posed(b.delta);
  CorrectiveStats stats;
  const Positions d = invert_skinning(*b.mesh.topology, b.blended, b.mesh.positions,
                                      b.posed(Positions::Zero(b.delta.rows(), 3)), fixed, {}, &stats);
  EXPECT_EQ(stats.regularised, 1);
  EXPECT_LT(stats.max_inverted_residual, 1e-12);
  // Across x only the edge term acts: the delta is its neighbours' mean; along x it lies between
  // the fix's own value and that mean.
  Eigen::RowVector3d mean = Eigen::RowVector3d::Zero();
  int count = 0;
  for (const auto& [i, j] : b.mesh.topology->edges())
    if (i == v || j == v) mean += d.row(i == v ? j : i), ++count;
  mean /= count;
  EXPECT_NEAR(d(v, 1), mean(1), 1e-6);
  EXPECT_NEAR(d(v, 2), mean(2), 1e-6);
  EXPECT_GE(d(v, 0), std::min(b.delta(v, 0), mean(0)) - 1e-12);
  EXPECT_LE(d(v, 0), std::max(b.delta(v, 0), mean(0)) + 1e-12);
}

TEST(Corrective, ZeroWeightsTakeTheLeastSquaresToo) {
  Blends b;
  const int v = 3 * 13 + 4;
  b.blended[v] = {Eigen::Matrix3d::Zero(), Eigen::Vector3d::Zero()};  // a vertex no joint weighs
  Positions fixed = b.posed(b.delta);
  fixed.row(v) += Eigen::RowVector3d(0.1, 0, 0);  // a fix skinning cannot reach there
  CorrectiveStats stats;
  const Positions d = invert_skinning(*b.mesh.topology, b.blended, b.mesh.positions,
                                      b.posed(Positions::Zero(b.delta.rows(), 3)), fixed, {}, &stats);
  EXPECT_EQ(stats.regularised, 1);
  EXPECT_TRUE(d.allFinite());
  EXPECT_NEAR(stats.max_residual, (fixed.row(v) - b.blended[v].shift.transpose()).norm(), 1e-12);
  EXPECT_LT(stats.max_inverted_residual, 1e-12);
}

TEST(Corrective, AppendedAfterTheFileTargetsWithThePoseInTheExtras) {
  const std::string dir = test::make_temp_dir("corrective_store");
  Document doc = load_document(test::write_skinned_tube(dir, "tube"));
  const Rig rig = read_rig(doc);
  const Pose pose = evaluate_pose(doc, rig, {"Bend", 0.75});
  Positions fixed = posed_positions(doc, rig, pose);
  fixed.row(40) += Eigen::RowVector3d(0, 0.05, 0);
  CorrectiveStats stats;
  const Positions sculpt = corrective_sculpt(doc, rig, pose, fixed, {}, &stats);
  EXPECT_EQ(stats.moved, 1);
  add_corrective(doc, "elbow_fix", sculpt, rig, pose);
  EXPECT_THROW(add_corrective(doc, "elbow_fix", sculpt, rig, pose), Error);
  save_document(doc, dir + "/out.glb");

  const Document back = load_document(dir + "/out.glb");
  EXPECT_EQ(back.gltf->target_names[0], (std::vector<std::string>{"Swell", "elbow_fix"}));
  const int s = back.find_sculpt("elbow_fix");
  ASSERT_GE(s, 0);
  EXPECT_LT((back.sculpt_positions(s) - sculpt).cwiseAbs().maxCoeff(), 1e-6);
  const tinygltf::Value& recorded = back.gltf->model.meshes[0].extras.Get(kCorrectivePosesKey).Get("elbow_fix");
  EXPECT_EQ(recorded.Get("animation").Get<std::string>(), "Bend");
  EXPECT_EQ(recorded.Get("time").GetNumberAsDouble(), 0.75);
  const tinygltf::Value& elbow = recorded.Get("joints").Get("elbow").Get("rotation");
  const Eigen::Quaterniond q(elbow.Get(3).GetNumberAsDouble(), elbow.Get(0).GetNumberAsDouble(),
                             elbow.Get(1).GetNumberAsDouble(), elbow.Get(2).GetNumberAsDouble());
  EXPECT_NEAR(q.angularDistance(pose.scene.nodes[1].rotation), 0, 1e-12);
  // Skinning the read-back character with the corrective at 1 gives the fixed mesh.
  const Rig back_rig = read_rig(back);
  Pose back_pose = evaluate_pose(back, back_rig, {"Bend", 0.75});
  back_pose.weights[s][0] = 1;
  EXPECT_LT((posed_positions(back, back_rig, back_pose) - fixed).cwiseAbs().maxCoeff(), 1e-6);
}

}  // namespace
}  // namespace sk
