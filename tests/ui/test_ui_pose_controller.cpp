// PoseController: the pose control's state (animation, clamped time, play wrapping at the end),
// the posed mesh against the tube's rotation written out by hand (the active sculpt at its preview
// weight on top of the file's weights), and Apply as a corrective that,
// skinned at that pose, gives the fixed mesh back, as one undo entry that also undoes the extras;
// an edit that moves nothing adds no corrective.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <sstream>

#include "app/ui/pose_controller.h"
#include "core/io/io.h"
#include "tests/support/skinned_tube.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

struct Fixture {
  test::SkinnedTube tube;
  ui::DocumentSession session;
  ui::PoseController pose;
  explicit Fixture(const char* name, test::SkinnedTube t = {})
      : tube(t), session(load_document(test::write_skinned_tube(test::make_temp_dir(name), "tube", t))) {
    pose.set_document(session.document());
    session.set_active_sculpt(-1);  // every morph weight as the file has it at the pose
  }
};

TEST(UiPose, AnimationTimeAndPlay) {
  Fixture f("ui-pose-state");
  ASSERT_TRUE(f.pose.available());
  ASSERT_EQ(f.pose.animations().size(), 1u);
  EXPECT_EQ(f.pose.animations()[0].name, "Bend");
  EXPECT_FALSE(f.pose.posed());
  EXPECT_TRUE(f.pose.spec().animation.empty());
  f.pose.set_playing(true);
  EXPECT_FALSE(f.pose.playing());  // nothing plays at the bind pose
  f.pose.set_animation(0);
  f.pose.set_time(1.7);
  EXPECT_EQ(f.pose.time(), 1.0);  // the last key
  f.pose.set_time(-1);
  EXPECT_EQ(f.pose.time(), 0.0);
  f.pose.set_time(0.9);
  EXPECT_FALSE(f.pose.tick(0.3));  // paused
  f.pose.set_playing(true);
  EXPECT_TRUE(f.pose.tick(0.3));
  EXPECT_NEAR(f.pose.time(), 0.2, 1e-12);  // wrapped past 1 s
  EXPECT_EQ(pose_label(f.pose.spec()), pose_label({"Bend", f.pose.time()}));
  f.pose.set_animation(5);
  EXPECT_EQ(f.pose.animation(), 0);
  EXPECT_FALSE(f.pose.playing());
  f.pose.set_animation(-1);
  EXPECT_FALSE(f.pose.posed());
}

TEST(UiPose, UnskinnedDocumentLeavesTheControlUnavailable) {
  test::SkinnedTube plain;
  plain.skinned = false;
  Fixture f("ui-pose-plain", plain);
  EXPECT_FALSE(f.pose.available());
  EXPECT_FALSE(f.pose.unavailable_reason().empty());
  f.pose.set_animation(0);
  EXPECT_FALSE(f.pose.posed());
}

TEST(UiPose, PosedMeshIsTheTubeBentAtTheElbow) {
  Fixture f("ui-pose-mesh");
  f.pose.set_animation(0);
  f.pose.set_time(0.5);  // linear keys 0°→90°: slerp halfway is 45°
  const Positions& posed = f.pose.positions(f.session);
  const std::uint64_t version = f.pose.version();
  const Eigen::Matrix3d r = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d elbow(f.tube.elbow, 0, 0);
  int rigid = 0, still = 0;
  for (int v = 0; v < posed.rows(); ++v) {
    const Eigen::Vector3d x = test::tube_vertex(f.tube, v);
    const Eigen::Vector3d shaped = x + f.tube.swell_weight * test::tube_swell(f.tube, x);
    const double w = test::tube_elbow_weight(f.tube, x);
    if (w != 0 && w != 1) continue;
    const Eigen::Vector3d expected = w == 1 ? Eigen::Vector3d(r * (shaped - elbow) + elbow) : shaped;
    EXPECT_NEAR((posed.row(v).transpose() - expected).norm(), 0, 1e-6) << v;
    ++(w == 1 ? rigid : still);
  }
  EXPECT_GT(rigid, 0);
  EXPECT_GT(still, 0);
  f.pose.positions(f.session);
  EXPECT_EQ(f.pose.version(), version);  // unchanged pose: no new mesh
  f.pose.set_time(1);
  f.pose.positions(f.session);
  EXPECT_NE(f.pose.version(), version);
}

TEST(UiPose, ApplyStoresACorrectiveThatSkinsBackToTheFixAndUndoes) {
  Fixture f("ui-pose-apply");
  f.pose.set_animation(0);
  f.pose.set_time(1);
  Positions fixed = f.pose.positions(f.session);
  for (int v = 0; v < fixed.rows(); ++v) {
    const double w = test::tube_elbow_weight(f.tube, test::tube_vertex(f.tube, v));
    if (w > 0.2 && w < 0.8) fixed.row(v) += Eigen::RowVector3d(0.01, 0.02, -0.005) * w;
  }
  const Document& doc = f.session.document();
  const auto gltf_before = doc.gltf;
  const size_t sculpts_before = doc.sculpts.size();
  const std::string name = f.pose.default_name(f.session);
  EXPECT_EQ(name, "corrective_Bend_1");
  CorrectiveStats stats;
  ASSERT_EQ(f.pose.apply(f.session, fixed, name, &stats), "");
  EXPECT_GT(stats.moved, 0);
  EXPECT_EQ(stats.regularised, 0);
  ASSERT_EQ(doc.sculpts.size(), sculpts_before + 1);
  EXPECT_EQ(doc.sculpts.back().name, name);
  EXPECT_EQ(f.session.active_sculpt(), static_cast<int>(sculpts_before));
  EXPECT_EQ(f.pose.default_name(f.session), "corrective_Bend_1_2");
  EXPECT_NE(f.pose.apply(f.session, fixed, name), "");  // the name is taken now
  // Active at weight 1, the new corrective shows: the viewport's posed mesh is the fix.
  EXPECT_LT((f.pose.positions(f.session) - fixed).cwiseAbs().maxCoeff(), 1e-9);
  f.session.set_preview_weight(0);
  EXPECT_GT((f.pose.positions(f.session) - fixed).cwiseAbs().maxCoeff(), 1e-3);

  // Skinned at that pose with the corrective at 1, the character is the fix.
  const Rig rig = read_rig(doc);
  Pose pose = evaluate_pose(doc, rig, {"Bend", 1});
  set_shape_weight(doc, pose, name, 1);
  EXPECT_LT((posed_positions(doc, rig, pose) - fixed).cwiseAbs().maxCoeff(), 1e-9);

  // Saved: the target and its pose in the mesh extras.
  const std::string out = test::make_temp_dir("ui-pose-apply-out") + "/out.gltf";
  save_document(doc, out);
  test::expect_valid_gltf(out, doc.path);
  const Document back = load_document(out);
  ASSERT_GE(back.find_sculpt(name), 0);
  std::stringstream json;
  json << std::ifstream(out).rdbuf();
  EXPECT_NE(json.str().find(kCorrectivePosesKey), std::string::npos);

  f.session.undo();
  EXPECT_EQ(doc.sculpts.size(), sculpts_before);
  EXPECT_EQ(doc.gltf, gltf_before);
  f.session.redo();
  ASSERT_EQ(doc.sculpts.size(), sculpts_before + 1);
  EXPECT_EQ(doc.sculpts.back().name, name);
  EXPECT_NE(doc.gltf, gltf_before);
}

TEST(UiPose, ApplyRefusesAtTheBindPose) {
  Fixture f("ui-pose-bind");
  const size_t sculpts_before = f.session.document().sculpts.size();
  EXPECT_NE(f.pose.apply(f.session, f.session.document().rest, "fix"), "");
  EXPECT_EQ(f.session.document().sculpts.size(), sculpts_before);
}

TEST(UiPose, ApplyOfAnEditThatMovesNothingAddsNoCorrective) {
  Fixture f("ui-pose-unmoved");
  f.pose.set_animation(0);
  f.pose.set_time(1);
  const Positions unchanged = f.pose.positions(f.session);
  const size_t sculpts_before = f.session.document().sculpts.size();
  const bool could_undo = f.session.history().can_undo();
  CorrectiveStats stats;
  EXPECT_EQ(f.pose.apply(f.session, unchanged, "fix", &stats), "the edit moved no vertex, so no corrective is added");
  EXPECT_EQ(stats.moved, 0);
  EXPECT_EQ(f.session.document().sculpts.size(), sculpts_before);
  EXPECT_EQ(f.session.history().can_undo(), could_undo);
}

}  // namespace
}  // namespace sk
