// Orbit camera maths: projection and rays agree, framing centres, zoom keeps the cursor point.
#include <gtest/gtest.h>

#include "app/ui/camera.h"

namespace {

using sk::ui::OrbitCamera;

OrbitCamera camera() {
  OrbitCamera c;
  c.width = 800;
  c.height = 600;
  c.yaw = 0.4;
  c.pitch = -0.3;
  c.distance = 7;
  c.target = Eigen::Vector3d(1, 2, 3);
  return c;
}

TEST(UiCamera, RayThroughProjectedPointHitsIt) {
  OrbitCamera c = camera();
  const Eigen::Vector3d p(1.5, 1.2, 2.1);
  const Eigen::Vector3d px = c.project(p);
  const sk::ui::Ray ray = c.ray_through(px.x(), px.y());
  const double t = (p - ray.origin).dot(ray.direction);
  EXPECT_LT((ray.origin + t * ray.direction - p).norm(), 1e-9);
}

TEST(UiCamera, ProjectionMatrixMatchesProject) {
  OrbitCamera c = camera();
  const Eigen::Vector3d p(0.3, 2.5, 4.0);
  Eigen::Vector4d clip = c.projection() * c.view() * p.homogeneous();
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  const Eigen::Vector3d px = c.project(p);
  EXPECT_NEAR((ndc.x() + 1) * c.width / 2, px.x(), 1e-9);
  EXPECT_NEAR((1 - ndc.y()) * c.height / 2, px.y(), 1e-9);
  EXPECT_GT(ndc.z(), -1);
  EXPECT_LT(ndc.z(), 1);
}

TEST(UiCamera, FrameCentresAndFitsSphere) {
  OrbitCamera c = camera();
  const Eigen::Vector3d centre(-4, 0, 9);
  c.frame(centre, 2.0);
  const Eigen::Vector3d px = c.project(centre);
  EXPECT_NEAR(px.x(), c.width / 2, 1e-9);
  EXPECT_NEAR(px.y(), c.height / 2, 1e-9);
  // A sphere point at the silhouette stays inside the smaller screen dimension.
  const double r_px = 2.0 / c.world_per_pixel(c.distance);
  EXPECT_LT(r_px, c.height / 2);
  EXPECT_GT(r_px, c.height / 2 * 0.7);
}

TEST(UiCamera, ZoomToKeepsPointUnderCursor) {
  OrbitCamera c = camera();
  const Eigen::Vector3d p(2, 1, 2);
  const Eigen::Vector3d before = c.project(p);
  c.zoom_to(0.5, p);
  const Eigen::Vector3d after = c.project(p);
  EXPECT_NEAR(before.x(), after.x(), 1e-9);
  EXPECT_NEAR(before.y(), after.y(), 1e-9);
  EXPECT_NEAR(after.z(), before.z() * 0.5, 1e-9);
}

TEST(UiCamera, PresetsLookAlongAxes) {
  OrbitCamera c = camera();
  c.set_preset(sk::ui::ViewPreset::front);
  EXPECT_LT((c.eye() - c.target).normalized().cwiseAbs().z() - 1.0, 1e-12);
  EXPECT_NEAR((c.eye() - c.target).normalized().z(), 1.0, 1e-12);
  c.set_preset(sk::ui::ViewPreset::right);
  EXPECT_NEAR((c.eye() - c.target).normalized().x(), 1.0, 1e-12);
  c.set_preset(sk::ui::ViewPreset::top);
  EXPECT_NEAR((c.eye() - c.target).normalized().y(), 1.0, 1e-6);
}

TEST(UiCamera, PanMovesTargetInViewPlane) {
  OrbitCamera c = camera();
  const Eigen::Vector3d before = c.project(c.target);
  const Eigen::Vector3d old_target = c.target;
  c.pan(10, 0);
  // The old target moves 10 px right on screen.
  const Eigen::Vector3d moved = c.project(old_target);
  EXPECT_NEAR(moved.x() - before.x(), 10, 1e-6);
  EXPECT_NEAR(moved.y(), before.y(), 1e-6);
}

}  // namespace
