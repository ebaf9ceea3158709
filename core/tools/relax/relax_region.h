// Internal to core/tools/relax: the selected region in local order, built by the Relaxer and read
// by the explicit sweeps and the implicit solver, and the implicit solver's cached factorization.
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "core/numerics/sparse_cholesky.h"
#include "core/tools/relax/relax.h"

namespace sk {

// Moving vertices first (local 0..moving−1), then the fixed 1-ring halo; CSR rows only for moving.
struct Relaxer::Region {
  VertexWeights selection;  // the cache key, with pin_border
  bool pin_border = true;
  int pinned_border = 0;
  std::vector<int> vertices;  // local → global
  int moving = 0;
  std::vector<int> row_start, col;
  std::vector<double> weight;
  std::vector<Eigen::Vector3d> weighted_rest_edge;
  std::vector<Eigen::Vector2d> rest_spoke;
  std::vector<Eigen::Vector3d> rest_delta, rest_normal;
  std::vector<Eigen::Vector2d> rest_chart_delta;
  std::vector<double> normal_weight, strength;
  std::vector<char> closed;
  std::vector<int> strongest;  // ring position of the largest weight (first rotation guess)
};

struct Relaxer::ImplicitCache {
  std::vector<int> moving;  // the key: global ids of the moving vertices
  Eigen::SparseMatrix<double> A;  // rows δ_i over moving columns (A_ii = −Σ w)
  SparseCholesky cholesky;
};

// Unit normal of a 1-ring from its spoke vectors (closed rings also cross the last spoke with the
// first); zero when the ring is degenerate.
Eigen::Vector3d ring_normal(const Eigen::Vector3d* edges, int n, bool closed);

}  // namespace sk
