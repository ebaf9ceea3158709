// Poses: NAME@SECONDS parsing, the morph weights at a pose (the mesh's defaults under skinning),
// and the refusals of an unknown animation or a time outside it.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/base/error.h"
#include "core/io/io.h"
#include "core/rig/pose.h"
#include "tests/support/skinned_tube.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

TEST(Pose, ParsesNameAtSecondsAndBind) {
  const PoseSpec spec = parse_pose_spec("walk@cycle@0.25");
  EXPECT_EQ(spec.animation, "walk@cycle");
  EXPECT_EQ(spec.time, 0.25);
  EXPECT_TRUE(parse_pose_spec("bind").animation.empty());
  EXPECT_EQ(pose_label(spec), "walk@cycle@0.25");
  for (const char* bad : {"walk", "@1", "walk@", "walk@1s", "walk@nan"}) EXPECT_THROW(parse_pose_spec(bad), Error) << bad;
}

TEST(Pose, MorphWeightsAreTheMeshDefaults) {
  const test::SkinnedTube tube;
  const Document doc = load_document(test::write_skinned_tube(test::make_temp_dir("pose_weights"), "tube", tube));
  const Pose pose = evaluate_pose(doc, read_rig(doc), {"Bend", 0.5});
  const Positions shape = morphed_shape(doc, pose);
  for (int v = 0; v < doc.num_vertices(); ++v) {
    const Eigen::Vector3d x = test::tube_vertex(tube, v);
    EXPECT_NEAR((shape.row(v).transpose() - (x + tube.swell_weight * test::tube_swell(tube, x))).norm(), 0, 1e-6);
  }
}

TEST(Pose, CubicSplineRotationIsTheNormalizedHermite) {
  test::SkinnedTube tube;
  tube.interpolation = "CUBICSPLINE";
  const Document doc = load_document(test::write_skinned_tube(test::make_temp_dir("pose_cubic"), "tube", tube));
  const Pose pose = evaluate_pose(doc, read_rig(doc), {"Bend", 0.25});
  // Zero tangents: q = normalize((1 − h) q0 + h q1), h = 3u² − 2u³.
  const double h = 3 * 0.0625 - 2 * 0.015625, half = tube.bend_degrees * M_PI / 360;
  const double angle = 2 * std::atan2(h * std::sin(half), 1 - h + h * std::cos(half));
  EXPECT_NEAR(pose.scene.nodes[1].rotation.angularDistance(
                  Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()))), 0, 1e-6);
}

TEST(Pose, UnknownAnimationAndTimeOutsideAreRefused) {
  const std::string path = test::write_skinned_tube(test::make_temp_dir("pose_refused"), "tube");
  const Document doc = load_document(path);
  const Rig rig = read_rig(doc);
  for (const PoseSpec& spec : {PoseSpec{"Walk", 0.5}, PoseSpec{"Bend", 1.5}, PoseSpec{"Bend", -0.1}}) {
    try {
      evaluate_pose(doc, rig, spec);
      FAIL() << pose_label(spec);
    } catch (const Error& e) {
      EXPECT_EQ(e.where(), path);
      EXPECT_NE(e.problem().find(spec.animation == "Walk" ? "no animation named 'Walk' (it has 'Bend')" : "outside"),
                std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace sk
