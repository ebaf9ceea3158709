#include "core/numerics/rotation.h"

#include <Eigen/LU>
#include <Eigen/SVD>

namespace sk {

Eigen::Matrix3d closest_rotation(const Eigen::Matrix3d& M) {
  if (!M.allFinite() || M.isZero(0.0)) return Eigen::Matrix3d::Identity();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU();
  const Eigen::Matrix3d V = svd.matrixV();
  if ((U * V.transpose()).determinant() < 0) U.col(2) = -U.col(2);  // singular values sorted
  return U * V.transpose();
}

int refine_rotation(const Eigen::Matrix3d& M, Eigen::Quaterniond& q, int max_steps,
                    double tolerance) {
  Eigen::Matrix3d R = q.toRotationMatrix();
  int steps = 0;
  while (steps < max_steps) {
    const double step = rotation_newton_step(M, R);
    if (step < 0) break;
    ++steps;
    if (step < tolerance) break;
  }
  q = Eigen::Quaterniond(R).normalized();
  return steps;
}

}  // namespace sk
