#include <gtest/gtest.h>

#include <cmath>

#include "core/samples/procedural_arm.h"

namespace sk {
namespace {

ArmParams small_arm() {
  ArmParams p;
  p.rings = 40;
  p.segments = 16;
  return p;
}

TEST(ProceduralArm, ClosedOutwardQuadDominantMesh) {
  const Arm arm = make_arm(small_arm());
  const Topology& t = *arm.rest.topology;
  EXPECT_EQ(t.num_vertices(), (40 + 8) * 16 + 2);
  EXPECT_EQ(t.num_boundary_loops(), 0);
  EXPECT_EQ(t.num_components(), 1);
  EXPECT_TRUE(t.non_manifold_faces().empty());
  EXPECT_EQ(t.num_triangles(), 2 * 16);
  EXPECT_GT(enclosed_volume(t, arm.rest.positions), 0);
  for (const auto& w : arm.weights) {
    EXPECT_NEAR(w.sum(), 1.0, 1e-12);
    EXPECT_GE(w.minCoeff(), 0.0);
  }
}

// Identity bone transforms reproduce the rest up to the rounding of the weight sum.
TEST(ProceduralArm, ZeroPoseIsRest) {
  const Arm arm = make_arm(small_arm());
  const Positions posed = pose_arm(arm, 0, 0);
  EXPECT_LT((posed - arm.rest.positions).cwiseAbs().maxCoeff(), 1e-13);
}

// The wrist pole is rigidly attached to the forearm: a 90° elbow bend about +Z moves it from
// (L_upper + L_fore + cap, 0, 0) to (L_upper, L_fore + cap, 0).
TEST(ProceduralArm, ElbowBendMovesForearmRigidly) {
  const ArmParams p = small_arm();
  const Arm arm = make_arm(p);
  const int wrist_pole = arm.rest.topology->num_vertices() - 1;
  const Positions posed = pose_arm(arm, 90, 0);
  const double reach = arm.rest.positions(wrist_pole, 0) - p.upper_length;
  EXPECT_NEAR(posed(wrist_pole, 0), p.upper_length, 1e-9);
  EXPECT_NEAR(posed(wrist_pole, 1), reach, 1e-9);
  EXPECT_NEAR(posed(wrist_pole, 2), 0.0, 1e-9);
}

// Placing the character with a rotation Q and offset o poses it as Q·pose + o.
TEST(ProceduralArm, PoseFollowsCharacterOrientation) {
  ArmParams p = small_arm();
  const Arm model = make_arm(p);
  p.orientation = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  p.origin = Eigen::Vector3d(3, -2, 5);
  const Arm placed = make_arm(p);
  const Positions expected =
      (pose_arm(model, 70, 30) * p.orientation.transpose()).rowwise() + p.origin.transpose();
  EXPECT_LT((pose_arm(placed, 70, 30) - expected).cwiseAbs().maxCoeff(), 1e-10);
}

// The classic LBS artefact the sample exists to show: bending the elbow loses volume.
TEST(ProceduralArm, LinearBlendSkinningLosesVolumeAtTheElbow) {
  const Arm arm = make_arm(small_arm());
  const Topology& t = *arm.rest.topology;
  const double rest = enclosed_volume(t, arm.rest.positions);
  const double bent90 = enclosed_volume(t, pose_arm(arm, 90, 0));
  const double bent135 = enclosed_volume(t, pose_arm(arm, 135, 0));
  EXPECT_LT(bent90, 0.99 * rest);
  EXPECT_LT(bent135, bent90);
}

TEST(ProceduralArm, SampleDocumentHasNamedLbsSculpts) {
  const Document doc = make_sample_document(small_arm());
  ASSERT_EQ(doc.sculpts.size(), 4u);
  EXPECT_EQ(doc.sculpts[0].name, "elbow_bend_90");
  for (const auto& s : doc.sculpts) {
    EXPECT_EQ(s.shape.vertex_count(), doc.rest.rows());
    EXPECT_GT((s.shape.positions(doc.rest) - doc.rest).rowwise().norm().maxCoeff(), 1.0);
  }
}

}  // namespace
}  // namespace sk
