// The implicit (local/global) Relax solver: rotations fixed per round, the moving vertices solved
// in least squares with a factorization cached per region.
#include <Eigen/SparseCore>
#include <vector>

#include "core/base/error.h"
#include "core/numerics/rotation.h"
#include "core/numerics/sparse_cholesky.h"
#include "core/tools/relax/relax.h"
#include "core/tools/relax/relax_region.h"

namespace sk {

using Eigen::Vector3d;

namespace {

constexpr double kImplicitRegularization = 1e-8;

}  // namespace

void Relaxer::run_implicit(const Region& r, Buffers& buffers, const RelaxOptions& o,
                           RelaxStats& stats) {
  const int m = r.moving;
  const std::vector<int> key(r.vertices.begin(), r.vertices.begin() + m);
  if (!implicit_ || implicit_->moving != key) {
    auto cache = std::make_unique<ImplicitCache>();
    cache->moving = key;
    std::vector<Eigen::Triplet<double>> triplets;
    for (int i = 0; i < m; ++i) {
      double diagonal = 0.0;
      for (int e = r.row_start[i]; e < r.row_start[i + 1]; ++e) {
        diagonal -= r.weight[e];
        if (r.col[e] < m) triplets.emplace_back(i, r.col[e], r.weight[e]);
      }
      triplets.emplace_back(i, i, diagonal);
    }
    cache->A.resize(m, m);
    cache->A.setFromTriplets(triplets.begin(), triplets.end());
    Eigen::SparseMatrix<double> normal = cache->A.transpose() * cache->A;
    Eigen::SparseMatrix<double> identity(m, m);
    identity.setIdentity();
    normal += kImplicitRegularization * identity;
    if (!cache->cholesky.factor(normal))
      throw Error("relax implicit", "factorization failed: " + cache->cholesky.failure());
    implicit_ = std::move(cache);
    stats.factorizations = 1;
  }
  std::vector<double>& x = buffers[0];
  std::vector<double> start(x.begin(), x.begin() + 3 * m);
  Eigen::MatrixXd residual(m, 3);
  std::vector<Vector3d> edges;
  for (int round = 0; round < o.implicit_steps; ++round) {
    for (int i = 0; i < m; ++i) {
      const Eigen::Map<const Vector3d> xi(&x[3 * i]);
      const int row = r.row_start[i], valence = r.row_start[i + 1] - row;
      edges.resize(static_cast<size_t>(valence));
      Vector3d delta = Vector3d::Zero();
      Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
      for (int k = 0; k < valence; ++k) {
        edges[k] = Eigen::Map<const Vector3d>(&x[3 * r.col[row + k]]) - xi;
        delta += r.weight[row + k] * edges[k];
        C += edges[k] * r.weighted_rest_edge[row + k].transpose();
      }
      C += r.normal_weight[i] * ring_normal(edges.data(), valence, r.closed[i]) *
           r.rest_normal[i].transpose();
      residual.row(i) = (o.alpha * (closest_rotation(C) * r.rest_delta[i]) - delta).transpose();
    }
    const Eigen::MatrixXd correction =
        implicit_->cholesky.solve(implicit_->A.transpose() * residual);
    for (int i = 0; i < m; ++i)
      for (int c = 0; c < 3; ++c) x[3 * i + c] += correction(i, c);
  }
  for (int i = 0; i < m; ++i)
    for (int c = 0; c < 3; ++c)
      x[3 * i + c] = start[3 * i + c] + r.strength[i] * (x[3 * i + c] - start[3 * i + c]);
}

}  // namespace sk
