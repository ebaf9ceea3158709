// BrushController without a window: dab spacing along strokes, the mirror map on the symmetric
// sample (the quad sphere of `--sample sphere:N`), radius keys clamped to the slider's range.
#include <gtest/gtest.h>

#include <cmath>

#include "app/ui/brush_controller.h"
#include "core/mesh/primitives.h"

namespace {

using sk::ui::BrushController;

// Drives a stroke through `cursor` (one frame per point), every dab landing; returns the dabs.
std::vector<Eigen::Vector2d> stroke(BrushController& brush, const std::vector<Eigen::Vector2d>& cursor) {
  std::vector<Eigen::Vector2d> dabs;
  for (std::size_t k = 0; k < cursor.size(); ++k)
    for (const Eigen::Vector2d& p : brush.dab_points(cursor[k].x(), cursor[k].y(), k == 0)) {
      brush.landed(p.x(), p.y());
      dabs.push_back(p);
    }
  return dabs;
}

TEST(UiBrushController, DabsAlongAStrokeAreOneToTwoSpacingsApart) {
  BrushController brush;
  brush.set_radius_px(40);
  const double spacing = brush.spacing_px();
  EXPECT_DOUBLE_EQ(spacing, 10.0);
  // Slow frames (1 px), medium (7 px) and fast ones (95 px) along a diagonal.
  std::vector<Eigen::Vector2d> cursor;
  double t = 0;
  for (double step : {1.0, 7.0, 95.0, 3.0, 230.0})
    for (int k = 0; k < 12; ++k, t += step) cursor.emplace_back(100 + 0.6 * t, 50 + 0.8 * t);
  const auto dabs = stroke(brush, cursor);
  ASSERT_GT(dabs.size(), 10u);
  EXPECT_EQ(dabs.front(), cursor.front());
  for (std::size_t k = 1; k < dabs.size(); ++k) {
    const double d = (dabs[k] - dabs[k - 1]).norm();
    EXPECT_GE(d, spacing - 1e-9) << "dab " << k;
    EXPECT_LT(d, 2 * spacing + 1e-9) << "dab " << k;
  }
  // The stroke reaches the cursor: the last dab is within one spacing of where it ended.
  EXPECT_LT((dabs.back() - cursor.back()).norm(), spacing);
}

TEST(UiBrushController, SpacingIsMeasuredFromTheLastDabThatLanded) {
  BrushController brush;
  brush.set_radius_px(40);
  brush.landed(0, 0);
  EXPECT_TRUE(brush.dab_points(9.9, 0, false).empty());
  ASSERT_EQ(brush.dab_points(15, 0, false).size(), 1u);  // one spacing: the cursor itself
  // Missed dabs (off the mesh) do not move the origin: a later move is filled from (0, 0).
  const auto filled = brush.dab_points(45, 0, false);
  ASSERT_EQ(filled.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(filled[static_cast<std::size_t>(k)].x(), 11.25 * (k + 1), 1e-12);
  // A huge jump is capped at 64 dabs.
  EXPECT_EQ(brush.dab_points(1e5, 0, false).size(), 64u);
  // The small-radius floor: spacing never drops below 2 px.
  brush.set_radius_px(3);
  EXPECT_DOUBLE_EQ(brush.spacing_px(), 2.0);
}

TEST(UiBrushController, MirrorMapIsAnInvolutionOnTheSymmetricSample) {
  const sk::Mesh sphere = sk::make_quad_sphere(8, 10.0);
  BrushController brush;
  EXPECT_EQ(brush.mirror(sphere.positions), nullptr);  // symmetry off
  brush.symmetry = true;
  for (int axis = 0; axis < 3; ++axis) {
    brush.symmetry_axis = axis;
    const std::vector<int>* m = brush.mirror(sphere.positions);
    ASSERT_NE(m, nullptr);
    ASSERT_EQ(m->size(), static_cast<std::size_t>(sphere.positions.rows()));
    int on_plane = 0;
    for (int i = 0; i < sphere.positions.rows(); ++i) {
      const int j = (*m)[static_cast<std::size_t>(i)];
      ASSERT_GE(j, 0) << "axis " << axis << " vertex " << i;
      EXPECT_EQ((*m)[static_cast<std::size_t>(j)], i) << "axis " << axis;
      Eigen::RowVector3d reflected = sphere.positions.row(i);
      reflected[axis] = -reflected[axis];
      EXPECT_LT((sphere.positions.row(j) - reflected).norm(), 1e-9);
      on_plane += j == i;
    }
    EXPECT_GT(on_plane, 0);  // the vertices on the plane are their own mirror
    EXPECT_LT(on_plane, sphere.positions.rows() / 4);
  }
}

TEST(UiBrushController, RadiusKeysClampToTheSliderRange) {
  BrushController brush;
  brush.set_radius_px(40);
  brush.larger();
  EXPECT_DOUBLE_EQ(brush.radius_px(), 48);
  brush.smaller();
  EXPECT_NEAR(brush.radius_px(), 40, 1e-12);
  for (int k = 0; k < 100; ++k) brush.larger();
  EXPECT_EQ(brush.radius_px(), BrushController::kMaxRadiusPx);
  for (int k = 0; k < 100; ++k) brush.smaller();
  EXPECT_EQ(brush.radius_px(), BrushController::kMinRadiusPx);
  brush.set_radius_px(-5);
  EXPECT_EQ(brush.radius_px(), BrushController::kMinRadiusPx);
}

TEST(UiBrushController, DabRadiusScalesWithTheViewAndModesFollowTheModifiers) {
  BrushController brush;
  brush.set_radius_px(50);
  brush.strength = 0.3;
  brush.falloff = sk::Falloff::linear;
  const sk::BrushDab d = brush.dab(Eigen::Vector3d(1, 2, 3), 0.02, sk::BrushMode::smooth);
  EXPECT_DOUBLE_EQ(d.radius, 1.0);
  EXPECT_EQ(d.centre, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(d.strength, 0.3);
  EXPECT_EQ(d.falloff, sk::Falloff::linear);
  EXPECT_EQ(BrushController::mode_for(false, false), sk::BrushMode::add);
  EXPECT_EQ(BrushController::mode_for(true, false), sk::BrushMode::subtract);
  EXPECT_EQ(BrushController::mode_for(true, true), sk::BrushMode::subtract);
  EXPECT_EQ(BrushController::mode_for(false, true), sk::BrushMode::smooth);
}

}  // namespace
