#include "core/geometry/laplacian.h"

#include "core/base/enum_names.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

namespace sk {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

// A triangle's cotan stiffness is the Gram matrix of its edge vectors over 4·area
// (K_ij = e_i·e_j / 4A, e_i the edge opposite corner i), which is positive semi-definite for ANY
// triangle. Flooring the area at 1e-3·(longest edge)² bounds every |cot| by 1e3 on slivers and
// zero-area triangles while keeping K semi-definite (clamping each cotangent separately does not).
void add_triangle_stiffness(const int (&local)[3], const Eigen::Vector3d (&pos)[3],
                            Eigen::MatrixXd& fan) {
  const Eigen::Vector3d edge[3] = {pos[2] - pos[1], pos[0] - pos[2], pos[1] - pos[0]};
  const double longest = std::max({edge[0].squaredNorm(), edge[1].squaredNorm(),
                                   edge[2].squaredNorm()});
  if (longest == 0.0) return;  // all three corners coincide: no gradient to penalise
  const double twice_area = std::max(edge[2].cross(-edge[1]).norm(), 1e-3 * longest);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) fan(local[a], local[b]) += edge[a].dot(edge[b]) / (2 * twice_area);
}

// Affine weights (Σ w = 1) of the virtual vertex minimising Σ_i |area(p, x_i, x_{i+1})|².
// The area vector of fan triangle i is ½(c_i + e_i × p) with c_i = x_i × x_{i+1},
// e_i = x_{i+1} − x_i, so p solves the 3×3 normal equations Σ(|e|²I − eeᵀ) p = Σ e_i × c_i.
// The corners are centred and scaled to unit size first (w is similarity-invariant), so the
// rank test is scale-free; w is the minimum-norm affine combination.
Eigen::VectorXd virtual_vertex_weights(const Eigen::MatrixX3d& corners) {
  const int n = static_cast<int>(corners.rows());
  const Eigen::RowVector3d centroid = corners.colwise().mean();
  Eigen::MatrixX3d x = corners.rowwise() - centroid;
  const double size = x.rowwise().norm().maxCoeff();
  if (!(size > 0.0)) return Eigen::VectorXd::Constant(n, 1.0 / n);  // collapsed to a point
  x /= size;
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d xi = x.row(i), xj = x.row((i + 1) % n);
    const Eigen::Vector3d e = xj - xi, c = xi.cross(xj);
    normal += e.squaredNorm() * Eigen::Matrix3d::Identity() - e * e.transpose();
    rhs += e.cross(c);
  }
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  // centroid for degenerate (collinear) polygons
  Eigen::LDLT<Eigen::Matrix3d> ldlt(normal);
  if (ldlt.info() == Eigen::Success && ldlt.isPositive() &&
      std::abs(ldlt.vectorD().minCoeff()) > 1e-12 * normal.trace())
    p = ldlt.solve(rhs);
  Eigen::MatrixXd affine(4, n);
  affine.topRows(3) = x.transpose();
  affine.row(3).setOnes();
  Eigen::Vector4d target(p.x(), p.y(), p.z(), 1.0);
  return affine.completeOrthogonalDecomposition().solve(target);
}

// Fallback for a numerically zero-area polygon (collinear corners, collapsed face): the graph
// Laplacian of its boundary cycle with the weight ½ a square's edge gets from one face, so K
// stays semi-definite with only constants in its null space on the face. No mass is added (the
// face has no area); its vertices get mass from their other faces, or the caller's floor.
void add_degenerate_face(std::span<const int> face, Triplets& stiffness) {
  const int n = static_cast<int>(face.size());
  for (int i = 0; i < n; ++i) {
    const int a = face[i], b = face[(i + 1) % n];
    stiffness.emplace_back(a, b, -0.5);
    stiffness.emplace_back(b, a, -0.5);
    stiffness.emplace_back(a, a, 0.5);
    stiffness.emplace_back(b, b, 0.5);
  }
}

void add_polygon_face(std::span<const int> face, const Positions& positions, Triplets& stiffness,
                      Eigen::VectorXd& mass) {
  const int n = static_cast<int>(face.size());
  Eigen::MatrixX3d corners(n, 3);
  for (int i = 0; i < n; ++i) corners.row(i) = positions.row(face[i]);
  const Eigen::VectorXd w = virtual_vertex_weights(corners);
  const Eigen::Vector3d p = corners.transpose() * w;

  // Cotan stiffness and lumped mass of the fan (local vertex n = the virtual vertex).
  Eigen::MatrixXd fan = Eigen::MatrixXd::Zero(n + 1, n + 1);
  Eigen::VectorXd fan_mass = Eigen::VectorXd::Zero(n + 1);
  double fan_area = 0, squared_perimeter = 0;
  for (int i = 0; i < n; ++i) {
    const int tri[3] = {n, i, (i + 1) % n};
    const Eigen::Vector3d pos[3] = {p, corners.row(i).transpose(),
                                    corners.row((i + 1) % n).transpose()};
    add_triangle_stiffness(tri, pos, fan);
    const double third_area = (pos[1] - pos[0]).cross(pos[2] - pos[0]).norm() / 6.0;
    for (int corner : tri) fan_mass(corner) += third_area;
    fan_area += 3 * third_area;
    squared_perimeter += (pos[2] - pos[1]).squaredNorm();
  }
  if (!(fan_area > 1e-10 * squared_perimeter)) return add_degenerate_face(face, stiffness);
  Eigen::MatrixXd prolongation(n + 1, n);
  prolongation.topRows(n).setIdentity();
  prolongation.row(n) = w.transpose();
  const Eigen::MatrixXd local = prolongation.transpose() * fan * prolongation;
  for (int i = 0; i < n; ++i) {
    mass(face[i]) += fan_mass(i) + w(i) * fan_mass(n);
    for (int j = 0; j < n; ++j) stiffness.emplace_back(face[i], face[j], local(i, j));
  }
}

// K is invariant to a uniform scale and a translation of the geometry and M scales with its
// square, so both are built on the centred rest normalised to a unit bounding-box diagonal (no
// squared area overflows near 1e150 or underflows near 1e-150) and M is scaled back.
Laplacian build_polygon(const Topology& topology, const Positions& positions) {
  const int n = topology.num_vertices();
  const NormalizedPositions normalized = normalize_to_unit_diagonal(positions);
  Laplacian result;
  result.mass = Eigen::VectorXd::Zero(n);
  Triplets triplets;
  triplets.reserve(static_cast<size_t>(topology.face_vertices().size()) * 4);
  for (int f = 0; f < topology.num_faces(); ++f)
    add_polygon_face(topology.face(f), normalized.positions, triplets, result.mass);
  result.mass = (result.mass * normalized.diagonal) * normalized.diagonal;
  result.stiffness.resize(n, n);
  result.stiffness.setFromTriplets(triplets.begin(), triplets.end());
  result.stiffness.makeCompressed();
  return result;
}

Laplacian build_uniform(const Topology& topology) {
  const int n = topology.num_vertices();
  Triplets triplets;
  triplets.reserve(topology.edges().size() * 4);
  for (const auto& [a, b] : topology.edges()) {
    triplets.emplace_back(a, b, -1.0);
    triplets.emplace_back(b, a, -1.0);
    triplets.emplace_back(a, a, 1.0);
    triplets.emplace_back(b, b, 1.0);
  }
  Laplacian result;
  result.stiffness.resize(n, n);
  result.stiffness.setFromTriplets(triplets.begin(), triplets.end());
  result.stiffness.makeCompressed();
  result.mass = Eigen::VectorXd::Ones(n);
  return result;
}

}  // namespace

NormalizedPositions normalize_to_unit_diagonal(const Positions& positions) {
  NormalizedPositions result{positions, 1.0};
  if (positions.rows() == 0) return result;
  const Eigen::RowVector3d lo = positions.colwise().minCoeff();
  const Eigen::RowVector3d hi = positions.colwise().maxCoeff();
  const double diagonal = 2.0 * (0.5 * hi - 0.5 * lo).stableNorm();  // no overflow to ~1e308
  if (diagonal > 0.0 && std::isfinite(diagonal)) result.diagonal = diagonal;
  result.positions = (positions.rowwise() - (0.5 * lo + 0.5 * hi)) / result.diagonal;
  return result;
}

Laplacian build_laplacian(const Topology& topology, const Positions& positions,
                          LaplacianKind kind) {
  if (kind == LaplacianKind::uniform) return build_uniform(topology);
  return build_polygon(topology, positions);
}

constexpr EnumName<LaplacianKind> kLaplacianKinds[] = {{LaplacianKind::polygon, "polygon"},
                                                        {LaplacianKind::uniform, "uniform"}};

LaplacianKind parse_laplacian_kind(const std::string& name, const std::string& where) {
  return parse_enum<LaplacianKind>(name, kLaplacianKinds, "Laplacian", where);
}

const char* laplacian_kind_name(LaplacianKind kind) {
  return enum_name<LaplacianKind>(kind, kLaplacianKinds);
}

}  // namespace sk
