#include "tests/support/baselines/delta_mush.h"

#include <algorithm>
#include <cmath>

#include "core/base/error.h"

namespace sk {
namespace {

struct CornerFrame {
  Eigen::Matrix3d frame;  // columns x̂, ŷ, ẑ
  double weight;          // |acos(a·b)|
};

// Frame of the corner at v with face neighbours prev and next (Corrective Smooth's construction).
CornerFrame corner_frame(const Positions& x, int prev, int v, int next) {
  const Eigen::Vector3d a = (x.row(prev) - x.row(v)).transpose().normalized();
  const Eigen::Vector3d b = (x.row(v) - x.row(next)).transpose().normalized();
  if ((a - b).norm() < 1e-6 || !a.allFinite() || !b.allFinite() || a.cross(b).norm() < 1e-12)
    return {Eigen::Matrix3d::Identity(), 0.0};
  const Eigen::Vector3d z = a.cross(b).normalized();
  const Eigen::Vector3d xh = (a + b).normalized();
  CornerFrame c;
  c.frame.col(0) = xh;
  c.frame.col(1) = z.cross(xh);
  c.frame.col(2) = z;
  c.weight = std::abs(std::acos(std::clamp(a.dot(b), -1.0, 1.0)));
  return c;
}

template <class PerCorner>
void for_each_corner(const Topology& t, PerCorner&& visit) {
  int corner = 0;
  for (int f = 0; f < t.num_faces(); ++f) {
    const auto face = t.face(f);
    const int m = static_cast<int>(face.size());
    for (int k = 0; k < m; ++k, ++corner)
      visit(corner, face[(k + m - 1) % m], face[k], face[(k + 1) % m]);
  }
}

}  // namespace

Positions uniform_smooth(const Topology& t, const Positions& x, const VertexWeights& mask,
                         const DeltaMushOptions& options) {
  Positions a = x, b = x;
  const int n = t.num_vertices();
  for (int it = 0; it < options.iterations; ++it) {
    for (int v = 0; v < n; ++v) {
      const auto ring = t.ring(v);
      if (ring.empty() || !(mask[v] > 0)) continue;
      Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
      for (int j : ring) sum += a.row(j) - a.row(v);
      b.row(v) = a.row(v) + options.factor * mask[v] / static_cast<double>(ring.size()) * sum;
    }
    std::swap(a, b);
  }
  return a;
}

DeltaMush::DeltaMush(TopologyPtr topology, const Positions& rest, const VertexWeights& mask,
                     const DeltaMushOptions& options)
    : topology_(std::move(topology)), mask_(mask), options_(options) {
  if (rest.rows() != topology_->num_vertices() || mask.size() != rest.rows())
    throw Error("delta mush", "rest, mask and topology sizes differ");
  const Positions smoothed = uniform_smooth(*topology_, rest, mask_, options_);
  corner_delta_.resize(topology_->face_vertices().size());
  for_each_corner(*topology_, [&](int c, int prev, int v, int next) {
    const CornerFrame f = corner_frame(smoothed, prev, v, next);
    corner_delta_[c] = f.frame.transpose() * (rest.row(v) - smoothed.row(v)).transpose();
  });
}

Positions DeltaMush::apply(const Positions& current) const {
  const int n = topology_->num_vertices();
  if (current.rows() != n) throw Error("delta mush", "input size differs from the rest");
  const Positions smoothed = uniform_smooth(*topology_, current, mask_, options_);
  Positions detail = Positions::Zero(n, 3);
  Eigen::VectorXd weight = Eigen::VectorXd::Zero(n);
  for_each_corner(*topology_, [&](int c, int prev, int v, int next) {
    const CornerFrame f = corner_frame(smoothed, prev, v, next);
    detail.row(v) += f.weight * (f.frame * corner_delta_[c]).transpose();
    weight[v] += f.weight;
  });
  Positions result = current;
  for (int v = 0; v < n; ++v)
    if (mask_[v] > 0 && weight[v] > 0) result.row(v) = smoothed.row(v) + detail.row(v) / weight[v];
  return result;
}

}  // namespace sk
