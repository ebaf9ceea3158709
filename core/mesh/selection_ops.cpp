#include "core/mesh/selection_ops.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/base/error.h"

namespace sk {
namespace {

void check_size(const VertexWeights& weights, int num_vertices, const char* where) {
  if (weights.size() != num_vertices)
    throw Error(where, "selection has " + std::to_string(weights.size()) +
                           " weights but the mesh has " + std::to_string(num_vertices) +
                           " vertices");
}

// Vertices within the dab and the brush factor at each (ascending by vertex). With a mirror map a
// vertex also receives the factor of its mirror image, the larger one when both are inside, so
// the factor is the same on both sides.
std::vector<std::pair<int, double>> dab_factors(const Positions& positions, const BrushDab& dab,
                                                const std::vector<int>* mirror) {
  std::vector<std::pair<int, double>> touched;
  const double r2 = dab.radius * dab.radius;
  for (int v = 0; v < positions.rows(); ++v) {
    const double d2 = (positions.row(v).transpose() - dab.centre).squaredNorm();
    if (d2 >= r2) continue;
    const double f = falloff_weight(dab.falloff, std::sqrt(d2) / dab.radius);
    if (f > 0) touched.emplace_back(v, f);
  }
  if (!mirror) return touched;
  const size_t direct = touched.size();
  const int n = static_cast<int>(positions.rows());
  for (size_t i = 0; i < direct; ++i) {
    const int m = (*mirror)[touched[i].first];
    if (m < -1 || m >= n)
      throw Error("selection brush", "mirror map entry " + std::to_string(m) + " out of range");
    if (m >= 0 && m != touched[i].first) touched.emplace_back(m, touched[i].second);
  }
  std::sort(touched.begin(), touched.end());
  // Equal vertices are adjacent with the larger factor last: keep that one.
  std::vector<std::pair<int, double>> merged;
  merged.reserve(touched.size());
  for (size_t i = 0; i < touched.size(); ++i)
    if (i + 1 == touched.size() || touched[i + 1].first != touched[i].first)
      merged.push_back(touched[i]);
  return merged;
}

double ring_average(const VertexWeights& weights, std::span<const int> ring) {
  double sum = 0;
  for (int u : ring) sum += weights[u];
  return sum / static_cast<double>(ring.size());
}


// Points bucketed in cubic cells: indices sorted by cell, and an open-addressing table from a cell
// to its range of the sorted indices.
class CellGrid {
 public:
  CellGrid(const Positions& x, double cell) : cell_(cell) {
    const int n = static_cast<int>(x.rows());
    std::vector<std::pair<Key, int>> sorted(n);
    for (int v = 0; v < n; ++v) sorted[v] = {key_of(x.row(v).transpose()), v};
    std::sort(sorted.begin(), sorted.end());
    order_.resize(n);
    for (int i = 0; i < n; ++i) order_[i] = sorted[i].second;
    size_t size = 16;
    while (size < 2 * static_cast<size_t>(n)) size *= 2;
    table_.resize(size);
    mask_ = size - 1;
    for (int i = 0; i < n;) {
      int j = i;
      while (j < n && sorted[j].first == sorted[i].first) ++j;
      size_t slot = hash(sorted[i].first) & mask_;
      while (table_[slot].begin >= 0) slot = (slot + 1) & mask_;
      table_[slot] = {sorted[i].first, i, j};
      i = j;
    }
  }

  // Calls visit(u) for every point u in the cells that overlap the cube of half-width r around p
  // (a superset of the points within distance r).
  template <class Visit>
  void for_each_near(const Eigen::Vector3d& p, double r, Visit&& visit) const {
    const Key lo = key_of((p.array() - r).matrix()), hi = key_of((p.array() + r).matrix());
    Key k;
    for (k[0] = lo[0]; k[0] <= hi[0]; ++k[0])
      for (k[1] = lo[1]; k[1] <= hi[1]; ++k[1])
        for (k[2] = lo[2]; k[2] <= hi[2]; ++k[2])
          if (const Slot* cell = find(k))
            for (int i = cell->begin; i < cell->end; ++i) visit(order_[i]);
  }

 private:
  using Key = std::array<std::int64_t, 3>;
  struct Slot {
    Key key{};
    int begin = -1, end = -1;
  };
  Key key_of(const Eigen::Vector3d& p) const {
    return {static_cast<std::int64_t>(std::floor(p.x() / cell_)),
            static_cast<std::int64_t>(std::floor(p.y() / cell_)),
            static_cast<std::int64_t>(std::floor(p.z() / cell_))};
  }
  static size_t hash(const Key& k) {
    std::uint64_t h = static_cast<std::uint64_t>(k[0]) * 0x9e3779b97f4a7c15ull ^
                      static_cast<std::uint64_t>(k[1]) * 0xc2b2ae3d27d4eb4full ^
                      static_cast<std::uint64_t>(k[2]) * 0x165667b19e3779f9ull;
    return static_cast<size_t>(h ^ (h >> 31));
  }
  const Slot* find(const Key& k) const {
    for (size_t slot = hash(k) & mask_;; slot = (slot + 1) & mask_) {
      if (table_[slot].begin < 0) return nullptr;
      if (table_[slot].key == k) return &table_[slot];
    }
  }

  double cell_;
  std::vector<int> order_;
  std::vector<Slot> table_;
  size_t mask_ = 0;
};
}  // namespace

const char* falloff_name(Falloff falloff) {
  switch (falloff) {
    case Falloff::smooth: return "smooth";
    case Falloff::linear: return "linear";
    case Falloff::constant: return "constant";
  }
  return "?";
}

double falloff_weight(Falloff falloff, double d) {
  if (!(d < 1)) return 0;  // also NaN
  d = std::max(d, 0.0);
  switch (falloff) {
    case Falloff::smooth:
      return (1 - d) * (1 - d) * (1 + 2 * d);  // 1 − (3d² − 2d³): flat at both ends
    case Falloff::linear:
      return 1 - d;
    case Falloff::constant:
      return 1;
  }
  return 0;
}

std::vector<int> apply_dab(VertexWeights& weights, const Topology& topology,
                           const Positions& positions, const BrushDab& dab,
                           const std::vector<int>* mirror) {
  const int n = topology.num_vertices();
  check_size(weights, n, "selection brush");
  if (positions.rows() != n)
    throw Error("selection brush", "positions have " + std::to_string(positions.rows()) +
                                       " rows but the mesh has " + std::to_string(n) + " vertices");
  if (mirror && static_cast<int>(mirror->size()) != n)
    throw Error("selection brush", "mirror map has " + std::to_string(mirror->size()) +
                                       " entries but the mesh has " + std::to_string(n) +
                                       " vertices");
  const double strength = std::clamp(dab.strength, 0.0, 1.0);
  if (!(dab.radius > 0) || !(strength > 0) || !dab.centre.allFinite()) return {};

  const auto touched = dab_factors(positions, dab, mirror);
  // New values are computed from the old weights first, so smoothing does not depend on the order
  // in which vertices are visited (and stays symmetric under the mirror).
  std::vector<double> updated(touched.size());
  for (size_t i = 0; i < touched.size(); ++i) {
    const auto [v, factor] = touched[i];
    const double w = weights[v], step = strength * factor;
    switch (dab.mode) {
      case BrushMode::add:
        updated[i] = std::min(1.0, w + step);
        break;
      case BrushMode::subtract:
        updated[i] = std::max(0.0, w - step);
        break;
      case BrushMode::smooth: {
        auto ring = topology.ring(v);
        updated[i] = ring.empty() ? w : std::clamp(w + step * (ring_average(weights, ring) - w), 0.0, 1.0);
        break;
      }
    }
  }
  std::vector<int> changed;
  for (size_t i = 0; i < touched.size(); ++i) {
    const int v = touched[i].first;
    if (updated[i] != weights[v]) {
      weights[v] = updated[i];
      changed.push_back(v);
    }
  }
  return changed;
}

void grow_selection(VertexWeights& weights, const Topology& topology) {
  check_size(weights, topology.num_vertices(), "grow selection");
  const VertexWeights before = weights;
  for (int v = 0; v < topology.num_vertices(); ++v) {
    if (before[v] > 0) continue;
    auto ring = topology.ring(v);
    if (std::any_of(ring.begin(), ring.end(), [&](int u) { return before[u] > 0; })) weights[v] = 1;
  }
}

void shrink_selection(VertexWeights& weights, const Topology& topology) {
  check_size(weights, topology.num_vertices(), "shrink selection");
  const VertexWeights before = weights;
  for (int v = 0; v < topology.num_vertices(); ++v) {
    if (!(before[v] > 0)) continue;
    auto ring = topology.ring(v);
    if (std::any_of(ring.begin(), ring.end(), [&](int u) { return !(before[u] > 0); }))
      weights[v] = 0;
  }
}

void invert_selection(VertexWeights& weights) { weights = (1.0 - weights.array()).matrix(); }

void select_connected(VertexWeights& weights, const Topology& topology, int seed) {
  check_size(weights, topology.num_vertices(), "select connected");
  if (seed < 0 || seed >= topology.num_vertices())
    throw Error("select connected", "vertex " + std::to_string(seed) + " is not in the mesh (" +
                                        std::to_string(topology.num_vertices()) + " vertices)");
  const auto& component = topology.component();
  for (int v = 0; v < topology.num_vertices(); ++v)
    if (component[v] == component[seed]) weights[v] = 1;
}

std::vector<int> mirror_map(const Positions& rest, int axis, double tolerance) {
  if (axis < 0 || axis > 2)
    throw Error("mirror map", "axis " + std::to_string(axis) + " is not 0 (x), 1 (y) or 2 (z)");
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw Error("mirror map", "tolerance must be a positive number");
  const int n = static_cast<int>(rest.rows());
  if (!rest.allFinite()) throw Error("mirror map", "rest positions are not all finite");
  if (n == 0) return {};

  // Cells of about the vertex spacing (a surface of n vertices: diagonal / √n) hold a few vertices
  // each, and a search with a small tolerance mostly stays in one cell. The lower bound on the
  // cell keeps integer cell keys in range for absurdly small tolerances.
  const double spacing = bounding_box_diagonal(rest) / std::sqrt(static_cast<double>(n));
  const CellGrid grid(rest, std::max({2 * tolerance, spacing, rest.cwiseAbs().maxCoeff() * 1e-12,
                                      std::numeric_limits<double>::min()}));
  // Nearest vertex to the mirror image of v within the tolerance (lowest index on ties), or −1.
  auto nearest_to_mirror = [&](int v) {
    Eigen::Vector3d p = rest.row(v).transpose();
    p[axis] = -p[axis];
    int best = -1;
    double best_d2 = tolerance * tolerance;
    grid.for_each_near(p, tolerance, [&](int u) {
      const double d2 = (rest.row(u).transpose() - p).squaredNorm();
      if (d2 < best_d2 || (d2 == best_d2 && (best < 0 || u < best))) {
        best = u;
        best_d2 = d2;
      }
    });
    return best;
  };
  std::vector<int> candidate(n);
  for (int v = 0; v < n; ++v) candidate[v] = nearest_to_mirror(v);
  // Keep only mutual matches, so the map is an involution (m[m[v]] = v) and a mirrored edit of a
  // symmetric selection stays symmetric.
  std::vector<int> map(n, -1);
  for (int v = 0; v < n; ++v)
    if (candidate[v] >= 0 && candidate[candidate[v]] == v) map[v] = candidate[v];
  return map;
}

}  // namespace sk
