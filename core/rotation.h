// Closest proper rotations (polar decomposition / Procrustes) used by Transfer and Relax.
#pragma once
#include <Eigen/Core>

namespace sk {

// Inputs: any 3×3 matrix M. Output: the rotation R (det +1) maximising tr(Rᵀ M), i.e. the rotation
// factor of M's polar decomposition; with M = Σ w b aᵀ it is the rotation best mapping a onto b
// (Kabsch). The sign of the smallest singular direction is flipped when needed so R is never a
// reflection. A zero matrix gives the identity.
Eigen::Matrix3d closest_rotation(const Eigen::Matrix3d& M);

}  // namespace sk
