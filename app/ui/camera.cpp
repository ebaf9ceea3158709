#include "app/ui/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sk::ui {

Eigen::Matrix3d OrbitCamera::rotation() const {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d OrbitCamera::eye() const { return target + distance * rotation().col(2); }

Eigen::Matrix4d OrbitCamera::view() const {
  const Eigen::Matrix3d r = rotation();
  Eigen::Matrix4d v = Eigen::Matrix4d::Identity();
  v.topLeftCorner<3, 3>() = r.transpose();
  v.topRightCorner<3, 1>() = -r.transpose() * eye();
  return v;
}

Eigen::Matrix4d OrbitCamera::projection() const {
  const double near_plane = std::max(distance * 0.01, 1e-4);
  const double far_plane = distance * 100.0;
  const double f = 1.0 / std::tan(fov_y / 2);
  const double aspect = width / std::max(height, 1.0);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = f / aspect;
  p(1, 1) = f;
  p(2, 2) = (far_plane + near_plane) / (near_plane - far_plane);
  p(2, 3) = 2 * far_plane * near_plane / (near_plane - far_plane);
  p(3, 2) = -1;
  return p;
}

void OrbitCamera::orbit(double dx, double dy) {
  yaw -= dx * 0.008;
  pitch = std::clamp(pitch - dy * 0.008, -1.55, 1.55);
}

void OrbitCamera::pan(double dx, double dy) {
  const Eigen::Matrix3d r = rotation();
  const double s = world_per_pixel(distance);
  target += (-dx * s) * r.col(0) + (dy * s) * r.col(1);
}

void OrbitCamera::dolly(double factor) { distance = std::max(distance * factor, 1e-4); }

void OrbitCamera::zoom_to(double factor, const Eigen::Vector3d& point) {
  // Scaling eye and target about the point keeps the point's pixel fixed.
  const Eigen::Vector3d new_eye = point + factor * (eye() - point);
  target = point + factor * (target - point);
  distance = (new_eye - target).norm();
}

void OrbitCamera::frame(const Eigen::Vector3d& centre, double radius) {
  target = centre;
  const double half = std::min(fov_y, fov_y * width / std::max(height, 1.0)) / 2;
  distance = std::max(radius, 1e-6) / std::sin(half) * 1.05;
}

void OrbitCamera::set_preset(ViewPreset preset) {
  const double half_pi = std::numbers::pi / 2;
  switch (preset) {
    case ViewPreset::front: yaw = 0; pitch = 0; break;
    case ViewPreset::back: yaw = std::numbers::pi; pitch = 0; break;
    case ViewPreset::right: yaw = half_pi; pitch = 0; break;
    case ViewPreset::left: yaw = -half_pi; pitch = 0; break;
    case ViewPreset::top: yaw = 0; pitch = -half_pi + 1e-4; break;
    case ViewPreset::bottom: yaw = 0; pitch = half_pi - 1e-4; break;
  }
}

Ray OrbitCamera::ray_through(double px, double py) const {
  const double ndc_x = 2 * px / width - 1;
  const double ndc_y = 1 - 2 * py / height;
  const double t = std::tan(fov_y / 2);
  const Eigen::Vector3d dir_cam(ndc_x * t * width / std::max(height, 1.0), ndc_y * t, -1);
  return {eye(), (rotation() * dir_cam).normalized()};
}

Eigen::Vector3d OrbitCamera::project(const Eigen::Vector3d& world) const {
  const Eigen::Vector3d c = rotation().transpose() * (world - eye());
  const double depth = -c.z();
  const double t = std::tan(fov_y / 2);
  const double ndc_x = c.x() / (depth * t * width / std::max(height, 1.0));
  const double ndc_y = c.y() / (depth * t);
  return {(ndc_x + 1) * width / 2, (1 - ndc_y) * height / 2, depth};
}

double OrbitCamera::world_per_pixel(double depth) const {
  return 2 * depth * std::tan(fov_y / 2) / std::max(height, 1.0);
}

}  // namespace sk::ui
