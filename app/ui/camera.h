// Orbit camera of the viewport (turntable around a target point), in plain Eigen so the brush and
// picking maths are testable without a window. Screen coordinates are pixels, origin top-left.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sk::ui {

enum class ViewPreset { front, back, right, left, top, bottom };

struct Ray {
  Eigen::Vector3d origin, direction;  // direction is unit length
};

class OrbitCamera {
 public:
  // Turntable angles in radians; distance from the target.
  double yaw = 0.0, pitch = 0.0, distance = 5.0;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double fov_y = 0.7;  // radians
  double width = 1280, height = 800;

  Eigen::Vector3d eye() const;
  Eigen::Matrix4d view() const;
  Eigen::Matrix4d projection() const;  // near/far follow the distance

  // Mouse gestures, deltas in pixels.
  void orbit(double dx, double dy);
  void pan(double dx, double dy);
  void dolly(double factor);                           // distance *= factor
  // Wheel zoom towards the point under the cursor (the world point stays under the cursor).
  void zoom_to(double factor, const Eigen::Vector3d& point_under_cursor);
  // Fits a sphere (centre, radius) into the view, keeping the direction.
  void frame(const Eigen::Vector3d& centre, double radius);
  void set_preset(ViewPreset preset);

  Ray ray_through(double px, double py) const;
  // Pixel coordinates (x, y) and view depth of a world point.
  Eigen::Vector3d project(const Eigen::Vector3d& world) const;
  // World-space length of one pixel at view depth `depth` (for screen-space brush radii).
  double world_per_pixel(double depth) const;

 private:
  Eigen::Matrix3d rotation() const;  // columns: right, up, back (camera → world)
};

}  // namespace sk::ui
