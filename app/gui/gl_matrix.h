// Eigen matrices as OpenGL uniforms.
#pragma once
#include <Eigen/Core>
#include <array>

namespace sk::gui {

// Column-major float copy of `m`, as GL wants it.
inline std::array<float, 16> to_gl(const Eigen::Matrix4d& m) {
  std::array<float, 16> out;
  Eigen::Map<Eigen::Matrix4f>(out.data()) = m.cast<float>();
  return out;
}

}  // namespace sk::gui
