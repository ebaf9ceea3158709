// Linear blend skinning of a glTF tube (tests/support/skinned_tube.h): influences read over
// JOINTS_0 and JOINTS_1 into document order, the bind pose leaves the shape exactly, and a bent
// elbow moves each vertex by the weighted rigid motions computed here from the tube's own weights.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/base/error.h"
#include "core/io/io.h"
#include "core/rig/pose.h"
#include "core/rig/skin.h"
#include "tests/support/skinned_tube.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

TEST(Skin, InfluencesOverBothSetsSumToOne) {
  test::SkinnedTube tube;
  tube.repeated_joint = true;  // the elbow in both sets: its two weights add up
  const Document doc = load_document(test::write_skinned_tube(test::make_temp_dir("skin_sets"), "tube", tube));
  const Rig rig = read_rig(doc);
  ASSERT_EQ(static_cast<int>(rig.first.size()), doc.num_vertices() + 1);
  EXPECT_EQ(rig.joint_nodes, (std::vector<int>{0, 1}));
  int with_second_set = 0;
  for (int v = 0; v < doc.num_vertices(); ++v) {
    double sum = 0, elbow = 0;
    for (int k = rig.first[v]; k < rig.first[v + 1]; ++k) {
      sum += rig.weight[k];
      if (rig.transforms[rig.transform[k]].node == 1) elbow += rig.weight[k];
    }
    with_second_set += rig.first[v + 1] - rig.first[v] == 3;
    EXPECT_NEAR(sum, 1, 1e-6);
    EXPECT_NEAR(elbow, test::tube_elbow_weight(tube, doc.rest.row(v).transpose()), 1e-6);
  }
  EXPECT_GT(with_second_set, 0);
}

TEST(Skin, BindPoseIsTheMorphedShapeAndABendIsTheWeightedRigidMotion) {
  const test::SkinnedTube tube;
  const Document doc = load_document(test::write_skinned_tube(test::make_temp_dir("skin_bend"), "tube", tube));
  const Rig rig = read_rig(doc);
  const Pose bind = evaluate_pose(doc, rig, {});
  const Positions shape = morphed_shape(doc, bind);
  EXPECT_EQ(Positions(posed_positions(doc, rig, bind)), shape);

  const Pose bent = evaluate_pose(doc, rig, {"Bend", 1.0});
  const Positions posed = posed_positions(doc, rig, bent);
  const Eigen::Vector3d elbow(tube.elbow, 0, 0);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(tube.bend_degrees * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  double worst = 0;
  for (int v = 0; v < doc.num_vertices(); ++v) {
    const Eigen::Vector3d x = shape.row(v).transpose();
    const double w = test::tube_elbow_weight(tube, doc.rest.row(v).transpose());
    const Eigen::Vector3d expected = (1 - w) * x + w * (turn * (x - elbow) + elbow);
    worst = std::max(worst, (posed.row(v).transpose() - expected).norm());
  }
  EXPECT_LT(worst, 1e-6);  // float32 weights and keys
}

TEST(Skin, AFileWithoutSkinIsRefusedNamingIt) {
  test::SkinnedTube tube;
  tube.skinned = false;
  const std::string path = test::write_skinned_tube(test::make_temp_dir("skin_none"), "tube", tube);
  try {
    read_rig(load_document(path));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where(), path);
    EXPECT_NE(e.problem().find("no skinned mesh"), std::string::npos);
  }
}

}  // namespace
}  // namespace sk
