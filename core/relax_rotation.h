// Warm-started rotation fitting for Relax: the explicit sweep needs the polar rotation of a 3×3
// cross-covariance per vertex per iteration, where an SVD (closest_rotation, ~1 µs) would cost
// 100× the rest of the update. Consecutive sweeps change C_i only slightly, so a few Newton steps
// on SO(3) from the previous rotation reach the same answer as closest_rotation.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sk {

// Inputs: M (3×3, the matrix whose polar rotation is wanted), q (unit quaternion: the current
// estimate), max_steps, tolerance on the step angle (radians).
// Output: q moved towards the maximiser of tr(Qᵀ M) over rotations Q by Newton steps
// ω = 2 (tr(P) I − sym P)⁻¹ axial(P − Pᵀ)/2 with P = M Rᵀ (a gradient step scaled by 1/|tr P|
// where that Hessian is not positive definite), each applied as q ← normalize((1, ω/2) q).
// Converges to closest_rotation(M) when M has rank ≥ 2 and q starts within its basin (any q not
// near a half-turn from it). Returns the number of steps taken.
int refine_rotation(const Eigen::Matrix3d& M, Eigen::Quaterniond& q, int max_steps,
                    double tolerance = 1e-14);

}  // namespace sk
