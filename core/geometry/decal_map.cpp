#include "core/geometry/decal_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace sk {
namespace {

// Relative thresholds (scale-free): a spoke shorter than this fraction of the longest counts as
// zero length; w̃ sums below this fraction of the squared mean spoke length count as collinear.
constexpr double kShortSpoke = 1e-10;
constexpr double kFlatSpread = 1e-8;
constexpr double kCollinearSum = 1e-6;

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

DecalMap evenly_spaced(const std::vector<double>& lengths, double opening) {
  DecalMap map;
  map.degenerate = true;
  const double n = static_cast<double>(lengths.size());
  for (size_t k = 0; k < lengths.size(); ++k) {
    const double phi = opening * static_cast<double>(k) / n;
    const double l = std::isfinite(lengths[k]) ? lengths[k] : 0.0;
    map.spokes.emplace_back(l * std::cos(phi), l * std::sin(phi));
  }
  return map;
}

}  // namespace

bool flatten_ring(const Eigen::Vector3d* edges, int n, bool closed, Eigen::Vector2d* spokes) {
  if (n < 2) return false;
  const int gaps = closed ? n : n - 1;
  // spokes[k].x() holds the angle of gap k (between spokes k and k+1) until spoke k replaces it.
  double total = 0.0;
  for (int k = 0; k < gaps; ++k) total += spokes[k].x() = angle_between(edges[k], edges[(k + 1) % n]);
  if (!(total > 1e-12)) return false;
  const double scale = (closed ? 2.0 : 1.0) * std::numbers::pi / total;
  double phi = 0.0;
  for (int k = 0; k < n; ++k) {
    const double gap = k < gaps ? spokes[k].x() : 0.0;
    spokes[k] = edges[k].norm() * Eigen::Vector2d(std::cos(phi), std::sin(phi));
    phi += gap * scale;
  }
  return true;
}

DecalMap decal_map(const Topology& topology, const Positions& x, int v) {
  const auto ring = topology.ring(v);
  const int n = static_cast<int>(ring.size());
  const bool boundary = topology.is_boundary_vertex(v);
  const double opening = boundary ? std::numbers::pi : 2.0 * std::numbers::pi;
  std::vector<Eigen::Vector3d> edges(n);
  std::vector<double> lengths(n);
  double longest = 0.0;
  for (int k = 0; k < n; ++k) {
    edges[k] = (x.row(ring[k]) - x.row(v)).transpose();
    lengths[k] = edges[k].norm();
    longest = std::max(longest, lengths[k]);
  }
  bool degenerate = n < 2 || !std::isfinite(longest) || longest == 0.0;
  for (int k = 0; k < n && !degenerate; ++k) degenerate = lengths[k] <= kShortSpoke * longest;
  if (degenerate) return evenly_spaced(lengths, opening);

  DecalMap map;
  map.spokes.resize(n);
  if (!flatten_ring(edges.data(), n, !boundary, map.spokes.data()))
    return evenly_spaced(lengths, opening);
  return map;
}

std::vector<double> span_aware_weights(const DecalMap& map, bool* used_fallback) {
  const int n = static_cast<int>(map.spokes.size());
  if (used_fallback) *used_fallback = n > 0;
  if (n == 0) return {};
  std::vector<double> uniform(n, 1.0 / n);
  if (map.degenerate || n < 2) return uniform;

  double mean_length = 0.0;
  for (const auto& u : map.spokes) mean_length += u.norm() / n;
  std::vector<double> w(n);
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d t = map.spokes[k].normalized();
    const Eigen::Vector2d t_perp(-t.y(), t.x());
    double c_min = std::numeric_limits<double>::infinity();
    double f_min = c_min, f_max = -c_min;
    for (int m = 0; m < n; ++m) {
      if (m == k) continue;
      c_min = std::min(c_min, t.dot(map.spokes[m]));
      const double f = t_perp.dot(map.spokes[m]);
      f_min = std::min(f_min, f);
      f_max = std::max(f_max, f);
    }
    w[k] = std::abs(c_min) * std::max(f_max - f_min, kFlatSpread * mean_length);
    sum += w[k];
  }
  if (!std::isfinite(sum) || sum <= kCollinearSum * mean_length * mean_length) return uniform;
  for (double& wk : w) wk /= sum;
  if (used_fallback) *used_fallback = false;
  return w;
}

}  // namespace sk
