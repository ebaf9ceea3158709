#include "relax_rotation.h"

namespace sk {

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
