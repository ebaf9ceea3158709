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

#include "core/mesh/mesh.h"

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
// [I; wᵀ]. Numerical safety: the geometry is normalised first (normalize_to_unit_diagonal;
// K is scale- and translation-invariant, M is scaled back by diagonal², finite for coordinates
// up to ~1e150), sliver fan triangles have their area floored so |cot| ≤ 1e3 and K stays
// positive semi-definite, and a zero-area polygon (collinear or collapsed corners) contributes
// the graph Laplacian of its edges (weight ½) and no mass.
Laplacian build_laplacian(const Topology& topology, const Positions& positions,
                          LaplacianKind kind);

// Inputs: positions. Output: the positions translated to their bounding-box centre and divided
// by its diagonal (computed without overflow), and that diagonal (1 for no or coincident points).
struct NormalizedPositions {
  Positions positions;
  double diagonal = 1.0;
};
NormalizedPositions normalize_to_unit_diagonal(const Positions& positions);

// "polygon" / "uniform"; throws sk::Error naming `where` for anything else.
LaplacianKind parse_laplacian_kind(const std::string& name, const std::string& where);
const char* laplacian_kind_name(LaplacianKind kind);

}  // namespace sk
