// Discrete Laplacians of polygon meshes: the uniform graph Laplacian and the geometric polygon
// Laplacian of Bunge, Herholz, Kazhdan & Botsch 2020 ("Polygon Laplacian Made Simple"), each as a
// symmetric positive semi-definite stiffness matrix K plus a lumped (diagonal) mass M.
//
// Sign convention: K = −Δ_weak, i.e. positive diagonal, Kᵀ = K, K·1 = 0, and the Dirichlet energy
// of a scalar field u is ½ uᵀ K u. The Laplace–Beltrami operator is −M⁻¹K.
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <optional>
#include <string>

#include "mesh.h"

namespace sk {

enum class LaplacianKind {
  polygon,  // Bunge et al. 2020 virtual-vertex refinement; equals cotan on triangles
  uniform,  // graph Laplacian over polygon edges (weight 1), M = I; geometry-independent
};

struct Laplacian {
  Eigen::SparseMatrix<double> stiffness;  // K, n×n, compressed column-major
  Eigen::VectorXd mass;                   // diag(M), n entries; > 0 except at isolated vertices
};

// Inputs: topology, positions (for `polygon`; ignored for `uniform`), kind.
// Output: K and lumped M. For `polygon`, each face gets a virtual vertex p = Σ w_j x_j (Σ w = 1)
// minimising the summed squared areas of its triangle fan (minimum-norm w); the fan's cotan
// stiffness and lumped mass are restricted back to the polygon through the prolongation
// [I; wᵀ]. Near-degenerate fan angles have their cotangent clamped to ±1e3 so K stays finite.
Laplacian build_laplacian(const Topology& topology, const Positions& positions,
                          LaplacianKind kind);

// "polygon" / "uniform" ↔ LaplacianKind (nullopt for an unknown name).
std::optional<LaplacianKind> parse_laplacian_kind(const std::string& name);
const char* laplacian_kind_name(LaplacianKind kind);

}  // namespace sk
