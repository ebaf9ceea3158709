#include "relax_rotation.h"

#include <cmath>

namespace sk {
namespace {

// 2 H⁻¹ a for symmetric H when H is positive definite (cofactor inverse); false otherwise.
bool newton_step(const Eigen::Matrix3d& H, const Eigen::Vector3d& a, Eigen::Vector3d& omega) {
  const double c00 = H(1, 1) * H(2, 2) - H(1, 2) * H(1, 2);
  const double c01 = H(0, 2) * H(1, 2) - H(0, 1) * H(2, 2);
  const double c02 = H(0, 1) * H(1, 2) - H(0, 2) * H(1, 1);
  const double det = H(0, 0) * c00 + H(0, 1) * c01 + H(0, 2) * c02;
  const double minor2 = H(0, 0) * H(1, 1) - H(0, 1) * H(0, 1);
  const double scale = H.diagonal().cwiseAbs().maxCoeff();
  if (!(H(0, 0) > 0 && minor2 > 0 && det > 1e-12 * scale * scale * scale)) return false;
  const double c11 = H(0, 0) * H(2, 2) - H(0, 2) * H(0, 2);
  const double c12 = H(0, 1) * H(0, 2) - H(0, 0) * H(1, 2);
  const double c22 = minor2;
  Eigen::Matrix3d inverse;
  inverse << c00, c01, c02, c01, c11, c12, c02, c12, c22;
  omega = (2.0 / det) * (inverse * a);
  return true;
}

}  // namespace

int refine_rotation(const Eigen::Matrix3d& M, Eigen::Quaterniond& q, int max_steps,
                    double tolerance) {
  for (int step = 0; step < max_steps; ++step) {
    const Eigen::Matrix3d P = M * q.toRotationMatrix().transpose();
    const Eigen::Vector3d a(0.5 * (P(2, 1) - P(1, 2)), 0.5 * (P(0, 2) - P(2, 0)),
                            0.5 * (P(1, 0) - P(0, 1)));
    const double trace = P.trace();
    const Eigen::Matrix3d H = trace * Eigen::Matrix3d::Identity() - 0.5 * (P + P.transpose());
    Eigen::Vector3d omega;
    if (!newton_step(H, a, omega)) {
      const double denominator = std::abs(trace) + 1e-300;
      omega = (2.0 / denominator) * a;
    }
    if (!omega.allFinite()) return step;
    const Eigen::Quaterniond turn(1.0, 0.5 * omega.x(), 0.5 * omega.y(), 0.5 * omega.z());
    q = (turn * q).normalized();
    if (omega.norm() < tolerance) return step + 1;
  }
  return max_steps;
}

}  // namespace sk
