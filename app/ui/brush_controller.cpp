#include "app/ui/brush_controller.h"

#include <algorithm>
#include <cmath>

namespace sk::ui {

void BrushController::set_radius_px(double r) { radius_px_ = std::clamp(r, kMinRadiusPx, kMaxRadiusPx); }

double BrushController::spacing_px() const { return std::max(2.0, radius_px_ * 0.25); }

std::vector<Eigen::Vector2d> BrushController::dab_points(double x, double y, bool first) const {
  const Eigen::Vector2d to(x, y);
  if (first) return {to};
  const double spacing = spacing_px(), gap = (to - last_dab_).norm();
  if (gap < spacing) return {};
  std::vector<Eigen::Vector2d> points;
  if (gap > 2 * spacing) {
    const int steps = std::min(64, static_cast<int>(gap / spacing));
    for (int k = 1; k < steps; ++k) points.push_back(last_dab_ + (double(k) / steps) * (to - last_dab_));
  }
  points.push_back(to);
  return points;
}

BrushDab BrushController::dab(const Eigen::Vector3d& centre, double world_per_pixel, BrushMode mode) const {
  BrushDab d;
  d.centre = centre;
  d.radius = radius_px_ * world_per_pixel;
  d.strength = strength;
  d.falloff = falloff;
  d.mode = mode;
  return d;
}

BrushMode BrushController::mode_for(bool ctrl, bool shift) {
  return ctrl ? BrushMode::subtract : shift ? BrushMode::smooth : BrushMode::add;
}

const std::vector<int>* BrushController::mirror(const Positions& rest) {
  if (!symmetry) return nullptr;
  if (mirror_axis_ != symmetry_axis) {
    mirror_ = mirror_map(rest, symmetry_axis, 1e-4 * bounding_box_diagonal(rest));
    mirror_axis_ = symmetry_axis;
  }
  return &mirror_;
}

}  // namespace sk::ui
