#include "core/geometry/raycast.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/base/error.h"

namespace sk {
namespace {

constexpr int kLeafSize = 4;
constexpr int kBins = 16;
// Below this depth splits are chosen by SAH; deeper (only for pathological layouts) by the object
// median, which halves the range, so the depth never exceeds kMaxSahDepth + log2(n).
constexpr int kMaxSahDepth = 40;
constexpr int kStackSize = 128;
// Boxes are tested with exit distances enlarged by a few rounding errors (Ize, "Robust BVH Ray
// Traversal"), so a ray grazing a box edge is never culled while its triangle would be hit.
constexpr double kExitScale = 1 + 4 * std::numeric_limits<double>::epsilon();
// A triangle seen at |sin| below this (ray in its plane, or a degenerate triangle) is skipped.
constexpr double kParallelSin = 1e-12;

struct Box {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  void extend(const Box& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  void extend(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  double half_area() const {
    const Eigen::Vector3d e = (hi - lo).cwiseMax(0.0);
    return e.x() * e.y() + e.y() * e.z() + e.z() * e.x();
  }
};

void check_rows(const Topology& topology, const Positions& positions) {
  if (positions.rows() != topology.num_vertices())
    throw Error("ray caster", "positions have " + std::to_string(positions.rows()) +
                                  " rows but the mesh has " +
                                  std::to_string(topology.num_vertices()) + " vertices");
}

// Entry distance of the ray into the box, or +inf when it misses it or enters beyond `limit`.
double enter_box(const double lo[3], const double hi[3], const Eigen::Vector3d& origin,
                 const Eigen::Vector3d& inverse, const std::array<bool, 3>& parallel,
                 double limit) {
  double enter = 0, leave = limit;
  for (int a = 0; a < 3; ++a) {
    if (parallel[a]) {
      if (origin[a] < lo[a] || origin[a] > hi[a]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double t0 = (lo[a] - origin[a]) * inverse[a], t1 = (hi[a] - origin[a]) * inverse[a];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1 * kExitScale);
  }
  return enter <= leave ? enter : std::numeric_limits<double>::infinity();
}

}  // namespace

RayCaster::RayCaster(TopologyPtr topology, const Positions& positions)
    : topology_(std::move(topology)), positions_(positions) {
  if (!topology_) throw Error("ray caster", "no topology");
  check_rows(*topology_, positions_);
  build();
}

void RayCaster::build() {
  const Topology& t = *topology_;
  const int n = t.num_faces();
  face_order_.resize(n);
  std::iota(face_order_.begin(), face_order_.end(), 0);
  nodes_.clear();
  if (n == 0) return;
  nodes_.reserve(2 * static_cast<size_t>(n));  // a binary tree with ≤ n leaves

  std::vector<Box> face_box(n);
  std::vector<Eigen::Vector3d> centroid(n);
  for (int f = 0; f < n; ++f) {
    for (int v : t.face(f)) face_box[f].extend(positions_.row(v).transpose());
    centroid[f] = 0.5 * (face_box[f].lo + face_box[f].hi);
  }

  struct Task {
    int node, begin, end, depth;
  };
  std::vector<Task> tasks{{0, 0, n, 0}};
  nodes_.emplace_back();
  while (!tasks.empty()) {
    const Task task = tasks.back();
    tasks.pop_back();
    Box bounds, centre_bounds;
    for (int i = task.begin; i < task.end; ++i) {
      bounds.extend(face_box[face_order_[i]]);
      centre_bounds.extend(centroid[face_order_[i]]);
    }
    Node& node = nodes_[task.node];
    for (int a = 0; a < 3; ++a) node.lo[a] = bounds.lo[a], node.hi[a] = bounds.hi[a];
    const int count = task.end - task.begin;
    if (count <= kLeafSize) {
      node.first = task.begin;
      node.count = count;
      continue;
    }

    int axis;
    const double extent = (centre_bounds.hi - centre_bounds.lo).maxCoeff(&axis);
    const double start = centre_bounds.lo[axis];
    auto* first = face_order_.data() + task.begin;
    auto* last = face_order_.data() + task.end;
    int* middle = first + count / 2;
    if (extent > 0 && task.depth < kMaxSahDepth) {
      // Binned SAH: cost of a split ∝ area(left)·n(left) + area(right)·n(right).
      auto bin_of = [&](int f) {
        return std::min(kBins - 1, static_cast<int>((centroid[f][axis] - start) / extent * kBins));
      };
      std::array<Box, kBins> bin_box;
      std::array<int, kBins> bin_count{};
      for (int* p = first; p != last; ++p) {
        const int b = bin_of(*p);
        bin_box[b].extend(face_box[*p]);
        ++bin_count[b];
      }
      std::array<double, kBins> right_cost{};
      Box right;
      int right_count = 0;
      for (int b = kBins - 1; b > 0; --b) {
        right.extend(bin_box[b]);
        right_count += bin_count[b];
        right_cost[b] = right_count ? right.half_area() * right_count : 0;
      }
      Box left;
      int left_count = 0, best_split = 1;
      double best_cost = std::numeric_limits<double>::infinity();
      for (int b = 1; b < kBins; ++b) {
        left.extend(bin_box[b - 1]);
        left_count += bin_count[b - 1];
        const double cost = (left_count ? left.half_area() * left_count : 0) + right_cost[b];
        if (left_count > 0 && left_count < count && cost < best_cost) {
          best_cost = cost;
          best_split = b;
        }
      }
      middle = std::partition(first, last, [&](int f) { return bin_of(f) < best_split; });
    }
    if (middle == first || middle == last || !(extent > 0) || task.depth >= kMaxSahDepth) {
      middle = first + count / 2;
      std::nth_element(first, middle, last,
                       [&](int a, int b) { return centroid[a][axis] < centroid[b][axis]; });
    }
    const int left_child = static_cast<int>(nodes_.size());
    nodes_[task.node].first = left_child;
    nodes_[task.node].count = 0;
    nodes_.emplace_back();
    nodes_.emplace_back();
    const int mid = static_cast<int>(middle - face_order_.data());
    tasks.push_back({left_child, task.begin, mid, task.depth + 1});
    tasks.push_back({left_child + 1, mid, task.end, task.depth + 1});
  }
}

void RayCaster::fit_leaf(Node& node) const {
  Box box;
  const Topology& t = *topology_;
  for (int i = node.first; i < node.first + node.count; ++i)
    for (int v : t.face(face_order_[i])) box.extend(positions_.row(v).transpose());
  for (int a = 0; a < 3; ++a) node.lo[a] = box.lo[a], node.hi[a] = box.hi[a];
}

void RayCaster::refit(const Positions& positions) {
  check_rows(*topology_, positions);
  positions_ = positions;
  // Children always come after their parent, so a reverse sweep sees children first.
  for (int i = static_cast<int>(nodes_.size()) - 1; i >= 0; --i) {
    Node& node = nodes_[i];
    if (node.count > 0) {
      fit_leaf(node);
      continue;
    }
    const Node& l = nodes_[node.first];
    const Node& r = nodes_[node.first + 1];
    for (int a = 0; a < 3; ++a) {
      node.lo[a] = std::min(l.lo[a], r.lo[a]);
      node.hi[a] = std::max(l.hi[a], r.hi[a]);
    }
  }
}

bool RayCaster::intersect_face(int f, const Eigen::Vector3d& origin,
                               const Eigen::Vector3d& direction, double& best) const {
  // Möller–Trumbore on each fan triangle (v0, vk, vk+1), without back-face culling.
  auto fv = topology_->face(f);
  const Eigen::Vector3d p0 = positions_.row(fv[0]).transpose();
  const Eigen::Vector3d to_origin = origin - p0;
  bool found = false;
  for (size_t k = 1; k + 1 < fv.size(); ++k) {
    const Eigen::Vector3d e1 = positions_.row(fv[k]).transpose() - p0;
    const Eigen::Vector3d e2 = positions_.row(fv[k + 1]).transpose() - p0;
    const Eigen::Vector3d p = direction.cross(e2);
    const double det = e1.dot(p);
    if (det * det <= kParallelSin * kParallelSin * e1.squaredNorm() * e2.squaredNorm()) continue;
    const double inv = 1.0 / det;
    const double u = to_origin.dot(p) * inv;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d q = to_origin.cross(e1);
    const double v = direction.dot(q) * inv;
    if (v < 0 || u + v > 1) continue;
    const double t = e2.dot(q) * inv;
    if (t >= 0 && t < best) {
      best = t;
      found = true;
    }
  }
  return found;
}

std::optional<RayHit> RayCaster::cast(const Eigen::Vector3d& origin,
                                      const Eigen::Vector3d& direction) const {
  const double length = direction.norm();
  if (nodes_.empty() || !(length > 0) || !std::isfinite(length) || !origin.allFinite())
    return std::nullopt;
  const Eigen::Vector3d d = direction / length;
  Eigen::Vector3d inverse;
  std::array<bool, 3> parallel;
  for (int a = 0; a < 3; ++a) {
    parallel[a] = d[a] == 0;
    inverse[a] = parallel[a] ? 0 : 1 / d[a];
  }

  double best = std::numeric_limits<double>::infinity();
  int best_face = -1;
  struct Entry {
    int node;
    double enter;
  };
  std::array<Entry, kStackSize> stack;
  int top = 0;
  const double root_enter = enter_box(nodes_[0].lo, nodes_[0].hi, origin, inverse, parallel, best);
  if (std::isfinite(root_enter)) stack[top++] = {0, root_enter};
  while (top > 0) {
    const Entry entry = stack[--top];
    if (entry.enter > best) continue;
    const Node& node = nodes_[entry.node];
    if (node.count > 0) {
      for (int i = node.first; i < node.first + node.count; ++i)
        if (intersect_face(face_order_[i], origin, d, best)) best_face = face_order_[i];
      continue;
    }
    const Node& l = nodes_[node.first];
    const Node& r = nodes_[node.first + 1];
    Entry near{node.first, enter_box(l.lo, l.hi, origin, inverse, parallel, best)};
    Entry far{node.first + 1, enter_box(r.lo, r.hi, origin, inverse, parallel, best)};
    if (far.enter < near.enter) std::swap(near, far);
    // Depth is bounded (see kMaxSahDepth), and each level defers at most one child.
    if (std::isfinite(far.enter)) stack[top++] = far;
    if (std::isfinite(near.enter)) stack[top++] = near;
  }
  if (best_face < 0) return std::nullopt;

  RayHit hit;
  hit.face = best_face;
  hit.distance = best;
  hit.point = origin + best * d;
  double nearest = std::numeric_limits<double>::infinity();
  for (int v : topology_->face(best_face)) {
    const double dist = (positions_.row(v).transpose() - hit.point).squaredNorm();
    if (dist < nearest) {
      nearest = dist;
      hit.vertex = v;
    }
  }
  return hit;
}

}  // namespace sk
