#include "rotation.h"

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

}  // namespace sk
