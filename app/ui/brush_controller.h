// The selection brush without a window: radius, strength, falloff, symmetry (with its mirror map)
// and the spacing of dabs along a stroke. The window layer casts each dab point onto the mesh and
// reports which ones landed.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/mesh/brush_settings.h"
#include "core/mesh/mesh.h"
#include "core/mesh/selection_ops.h"

namespace sk::ui {

class BrushController {
 public:
  static constexpr double kMinRadiusPx = brush_settings::radius_px.min;
  static constexpr double kMaxRadiusPx = brush_settings::radius_px.max;

  double radius_px() const { return radius_px_; }
  void set_radius_px(double r);  // clamped to [kMinRadiusPx, kMaxRadiusPx]
  void smaller() { set_radius_px(radius_px_ / 1.2); }  // the [ key
  void larger() { set_radius_px(radius_px_ * 1.2); }   // the ] key

  double strength = brush_settings::strength.fallback;
  Falloff falloff = static_cast<Falloff>(brush_settings::falloff.fallback);
  bool symmetry = false;
  int symmetry_axis = 0;  // mirror plane x_axis = 0 of the rest shape

  // Screen distance between dabs: a quarter of the radius, at least 2 px.
  double spacing_px() const;
  // Inputs: the cursor (window pixels) and whether it starts a stroke. Outputs: the points to dab,
  // in order. A stroke's first point is always dabbed; later ones wait until the cursor is a
  // spacing away from the last dab that landed, and a fast move is filled with evenly spaced dabs
  // (at most 64 per call).
  std::vector<Eigen::Vector2d> dab_points(double x, double y, bool first) const;
  // A dab at (x, y) hit the mesh: the next spacing is measured from here.
  void landed(double x, double y) { last_dab_ = {x, y}; }

  // The dab at a surface point, `world_per_pixel` world units per screen pixel there.
  BrushDab dab(const Eigen::Vector3d& centre, double world_per_pixel, BrushMode mode) const;
  // Ctrl subtracts, Shift smooths, otherwise add.
  static BrushMode mode_for(bool ctrl, bool shift);

  // The mirror partner of every vertex of `rest` across the symmetry plane (see sk::mirror_map),
  // built once per document and axis; nullptr while symmetry is off.
  const std::vector<int>* mirror(const Positions& rest);
  // A new document: the mirror map must be rebuilt.
  void forget_mesh() { mirror_axis_ = -1; }

 private:
  double radius_px_ = brush_settings::radius_px.fallback;
  Eigen::Vector2d last_dab_{-1e9, -1e9};
  std::vector<int> mirror_;
  int mirror_axis_ = -1;
};

}  // namespace sk::ui
