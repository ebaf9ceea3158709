// Closest proper rotations (polar decomposition / Procrustes) used by Transfer and Relax: an SVD
// for one-off fits, and warm-started Newton steps on SO(3) for Relax's sweeps, where consecutive
// sweeps change the cross-covariance only slightly and an SVD per vertex per sweep would dominate.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace sk {

// Inputs: any 3×3 matrix M. Output: the rotation R (det +1) maximising tr(Rᵀ M), i.e. the rotation
// factor of M's polar decomposition; with M = Σ w b aᵀ it is the rotation best mapping a onto b
// (Kabsch). The sign of the smallest singular direction is flipped when needed so R is never a
// reflection. A zero matrix gives the identity.
Eigen::Matrix3d closest_rotation(const Eigen::Matrix3d& M);

// Inputs: M (3×3, the matrix whose polar rotation is wanted), R (rotation matrix: the current
// estimate). Output: R ← turn(ω) R, one Newton step towards the maximiser of tr(Qᵀ M) over
// rotations Q: ω = 2 (tr(P) I − sym P)⁻¹ axial(P − Pᵀ)/2 with P = M Rᵀ (a gradient step scaled
// by 1/|tr P| where that Hessian is not positive definite); turn(ω) is the rotation of the unit
// quaternion normalize(1, ω/2) (Cayley form, no trigonometry). Returns |ω|, or a negative value
// (R unchanged) when ω is not finite. Inline: it is the explicit sweep's hot loop.
inline double rotation_newton_step(const Eigen::Matrix3d& M, Eigen::Matrix3d& R) {
  const Eigen::Matrix3d P = M * R.transpose();
  const double ax = 0.5 * (P(2, 1) - P(1, 2)), ay = 0.5 * (P(0, 2) - P(2, 0)),
               az = 0.5 * (P(1, 0) - P(0, 1));
  const double trace = P(0, 0) + P(1, 1) + P(2, 2);
  // H = tr(P) I − sym(P), inverted by cofactors when positive definite.
  const double h00 = trace - P(0, 0), h11 = trace - P(1, 1), h22 = trace - P(2, 2);
  const double h01 = -0.5 * (P(0, 1) + P(1, 0)), h02 = -0.5 * (P(0, 2) + P(2, 0)),
               h12 = -0.5 * (P(1, 2) + P(2, 1));
  const double c00 = h11 * h22 - h12 * h12, c01 = h02 * h12 - h01 * h22,
               c02 = h01 * h12 - h02 * h11;
  const double det = h00 * c00 + h01 * c01 + h02 * c02;
  const double minor2 = h00 * h11 - h01 * h01;
  const double scale = std::max({std::abs(h00), std::abs(h11), std::abs(h22)});
  double wx, wy, wz;
  if (h00 > 0 && minor2 > 0 && det > 1e-12 * scale * scale * scale) {
    const double c11 = h00 * h22 - h02 * h02, c12 = h01 * h02 - h00 * h12, c22 = minor2;
    const double f = 2.0 / det;
    wx = f * (c00 * ax + c01 * ay + c02 * az);
    wy = f * (c01 * ax + c11 * ay + c12 * az);
    wz = f * (c02 * ax + c12 * ay + c22 * az);
  } else {
    const double f = 2.0 / (std::abs(trace) + 1e-300);
    wx = f * ax, wy = f * ay, wz = f * az;
  }
  if (!std::isfinite(wx) || !std::isfinite(wy) || !std::isfinite(wz)) return -1.0;
  // Rotation of normalize(1, v), v = ω/2: I + 2/(1 + |v|²) ([v]× + [v]×²).
  const double vx = 0.5 * wx, vy = 0.5 * wy, vz = 0.5 * wz;
  const double s = 2.0 / (1.0 + vx * vx + vy * vy + vz * vz);
  Eigen::Matrix3d turn;
  turn << 1 - s * (vy * vy + vz * vz), s * (vx * vy - vz), s * (vx * vz + vy),
      s * (vx * vy + vz), 1 - s * (vx * vx + vz * vz), s * (vy * vz - vx),
      s * (vx * vz - vy), s * (vy * vz + vx), 1 - s * (vx * vx + vy * vy);
  R = turn * R;
  return std::sqrt(wx * wx + wy * wy + wz * wz);
}

// Inputs: M (3×3), q (unit quaternion: the current estimate), max_steps, tolerance on the step
// angle (radians). Output: q after up to max_steps rotation_newton_step()s, stopping once a step
// is below tolerance. Converges to closest_rotation(M) when M has rank ≥ 2 and q starts within
// its basin (any q not near a half-turn from it). Returns the number of steps taken.
int refine_rotation(const Eigen::Matrix3d& M, Eigen::Quaterniond& q, int max_steps,
                    double tolerance = 1e-14);

}  // namespace sk
