#include "laplacian.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

namespace sk {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

// Cotangent of the angle at `a` in triangle (a, b, c), clamped so slivers stay finite.
double clamped_cot(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  constexpr double kMaxCot = 1e3;
  const Eigen::Vector3d u = b - a, v = c - a;
  const double cross = u.cross(v).norm();
  const double dot = u.dot(v);
  if (cross <= std::abs(dot) / kMaxCot) return dot >= 0 ? kMaxCot : -kMaxCot;
  return dot / cross;
}

// Affine weights (Σ w = 1) of the virtual vertex minimising Σ_i |area(p, x_i, x_{i+1})|².
// The area vector of fan triangle i is ½(c_i + e_i × p) with c_i = x_i × x_{i+1},
// e_i = x_{i+1} − x_i, so p solves the 3×3 normal equations Σ(|e|²I − eeᵀ) p = Σ e_i × c_i.
// Coordinates are centred first for conditioning; w is the minimum-norm affine combination.
Eigen::VectorXd virtual_vertex_weights(const Eigen::MatrixX3d& corners) {
  const int n = static_cast<int>(corners.rows());
  const Eigen::RowVector3d centroid = corners.colwise().mean();
  const Eigen::MatrixX3d x = corners.rowwise() - centroid;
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
      std::abs(ldlt.vectorD().minCoeff()) > 1e-14 * std::max(1.0, normal.trace()))
    p = ldlt.solve(rhs);
  Eigen::MatrixXd affine(4, n);
  affine.topRows(3) = x.transpose();
  affine.row(3).setOnes();
  Eigen::Vector4d target(p.x(), p.y(), p.z(), 1.0);
  return affine.completeOrthogonalDecomposition().solve(target);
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
  for (int i = 0; i < n; ++i) {
    const int tri[3] = {n, i, (i + 1) % n};
    Eigen::Vector3d pos[3] = {p, corners.row(i).transpose(), corners.row((i + 1) % n).transpose()};
    for (int corner = 0; corner < 3; ++corner) {
      const int b = (corner + 1) % 3, c = (corner + 2) % 3;
      const double half_cot = 0.5 * clamped_cot(pos[corner], pos[b], pos[c]);
      fan(tri[b], tri[c]) -= half_cot;
      fan(tri[c], tri[b]) -= half_cot;
      fan(tri[b], tri[b]) += half_cot;
      fan(tri[c], tri[c]) += half_cot;
    }
    const double third_area = (pos[1] - pos[0]).cross(pos[2] - pos[0]).norm() / 6.0;
    for (int corner : tri) fan_mass(corner) += third_area;
  }
  Eigen::MatrixXd prolongation(n + 1, n);
  prolongation.topRows(n).setIdentity();
  prolongation.row(n) = w.transpose();
  const Eigen::MatrixXd local = prolongation.transpose() * fan * prolongation;
  for (int i = 0; i < n; ++i) {
    mass(face[i]) += fan_mass(i) + w(i) * fan_mass(n);
    for (int j = 0; j < n; ++j) stiffness.emplace_back(face[i], face[j], local(i, j));
  }
}

Laplacian build_polygon(const Topology& topology, const Positions& positions) {
  const int n = topology.num_vertices();
  Laplacian result;
  result.mass = Eigen::VectorXd::Zero(n);
  Triplets triplets;
  triplets.reserve(static_cast<size_t>(topology.face_vertices().size()) * 4);
  for (int f = 0; f < topology.num_faces(); ++f)
    add_polygon_face(topology.face(f), positions, triplets, result.mass);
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

Laplacian build_laplacian(const Topology& topology, const Positions& positions,
                          LaplacianKind kind) {
  if (kind == LaplacianKind::uniform) return build_uniform(topology);
  return build_polygon(topology, positions);
}

std::optional<LaplacianKind> parse_laplacian_kind(const std::string& name) {
  if (name == "polygon") return LaplacianKind::polygon;
  if (name == "uniform") return LaplacianKind::uniform;
  return std::nullopt;
}

const char* laplacian_kind_name(LaplacianKind kind) {
  return kind == LaplacianKind::uniform ? "uniform" : "polygon";
}

}  // namespace sk
