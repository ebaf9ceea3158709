#include "core/tools/symmetry/symmetry_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <map>
#include <numeric>
#include <sstream>
#include <tuple>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "core/base/enum_names.h"
#include "core/base/error.h"

namespace sk {
namespace {

constexpr EnumName<SymmetryMatch> kMatchNames[] = {
    {SymmetryMatch::position, "position"},
    {SymmetryMatch::topology, "topology"},
};

Eigen::Vector3d point(const Positions& x, int v) { return x.row(v).transpose(); }

// Uniform grid over the rest positions for nearest-vertex queries (exact for query points inside
// the grid's box, approximate outside it, which only the topological seeding asks for).
class NearestVertexGrid {
 public:
  explicit NearestVertexGrid(const Positions& x) : x_(x) {
    const int n = static_cast<int>(x.rows());
    lo_ = x.colwise().minCoeff().transpose();
    const Eigen::Vector3d extent = x.colwise().maxCoeff().transpose() - lo_;
    cell_ = std::max(extent.maxCoeff() / std::max(1.0, std::cbrt(n / 2.0)), 1e-300);
    for (int a = 0; a < 3; ++a) dims_[a] = std::clamp(int(extent[a] / cell_) + 1, 1, 256);
    cell_start_.assign(size_t(dims_[0]) * dims_[1] * dims_[2] + 1, 0);
    std::vector<int> cell_of(n);
    for (int v = 0; v < n; ++v) ++cell_start_[(cell_of[v] = cell_index(cell_coords(point(x, v)))) + 1];
    std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
    members_.resize(n);
    std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (int v = 0; v < n; ++v) members_[fill[cell_of[v]]++] = v;
  }

  // The vertex nearest to q and its distance (−1, inf for an empty mesh).
  std::pair<int, double> nearest(const Eigen::Vector3d& q) const {
    const std::array<int, 3> c = cell_coords(q);
    int best = -1;
    double best_d2 = INFINITY;
    const int max_r = std::max({dims_[0], dims_[1], dims_[2]});
    for (int r = 0; r <= max_r; ++r) {
      visit_shell(c, r, [&](int v) {
        const double d2 = (point(x_, v) - q).squaredNorm();
        if (d2 < best_d2 || (d2 == best_d2 && v < best)) best_d2 = d2, best = v;
      });
      if (best >= 0 && std::sqrt(best_d2) <= r * cell_) break;
    }
    return {best, std::sqrt(best_d2)};
  }

 private:
  std::array<int, 3> cell_coords(const Eigen::Vector3d& p) const {
    std::array<int, 3> c;
    for (int a = 0; a < 3; ++a)
      c[a] = static_cast<int>(std::clamp(std::floor((p[a] - lo_[a]) / cell_), 0.0, dims_[a] - 1.0));
    return c;
  }
  int cell_index(const std::array<int, 3>& c) const { return (c[2] * dims_[1] + c[1]) * dims_[0] + c[0]; }

  // Calls f on the members of the cells at Chebyshev distance exactly r from c.
  template <class F>
  void visit_shell(const std::array<int, 3>& c, int r, F&& f) const {
    for (int z = c[2] - r; z <= c[2] + r; ++z) {
      if (z < 0 || z >= dims_[2]) continue;
      for (int y = c[1] - r; y <= c[1] + r; ++y) {
        if (y < 0 || y >= dims_[1]) continue;
        const bool inner = std::abs(z - c[2]) < r && std::abs(y - c[1]) < r;
        for (int x = c[0] - r; x <= c[0] + r; x += (inner ? 2 * std::max(r, 1) : 1)) {
          if (x < 0 || x >= dims_[0]) continue;
          const int cell = cell_index({x, y, z});
          for (int i = cell_start_[cell]; i < cell_start_[cell + 1]; ++i) f(members_[i]);
        }
      }
    }
  }

  const Positions& x_;
  Eigen::Vector3d lo_;
  double cell_ = 1;
  std::array<int, 3> dims_{1, 1, 1};
  std::vector<int> cell_start_, members_;
};

// The mirror the seeds and scores use: x ↦ Q x + c. It starts as the plane's reflection; the
// seeds of a piece refine it by closest points (a reflection, det Q = −1), and the scores use the
// affine map fitted to every pair mapped so far, which is the reflection for a symmetric rest and
// also takes in a lean (a shear) exactly.
struct Mirror {
  Eigen::Matrix3d q;
  Eigen::Vector3d c;

  explicit Mirror(const SymmetryPlane& plane)
      : q(plane.reflection()), c(-2 * plane.offset * plane.normal) {}
  Eigen::Vector3d image(const Eigen::Vector3d& x) const { return q * x + c; }
  // Which side of the mirror x lies on, signed like the plane's normal (the plane's own signed
  // distance, doubled, for the plane's reflection).
  double side(const Eigen::Vector3d& x, const SymmetryPlane& plane) const { return plane.normal.dot(x - image(x)); }
};

// What a fit may change: the offset c only, c and a reflection Q, or c and any Q.
enum class MirrorFit { offset, reflection, affine };

// Pairs needed before the mirror is refitted to them.
constexpr size_t kMinFitPairs = 16;

// The map Q x + c that best takes each pair's first vertex to its second in least squares, Q as
// `fit` allows (a reflection: Kabsch with the sign of the last singular direction forced), or
// `fallback` when there are too few pairs or their spread is degenerate (on a line or a point).
Mirror fit_mirror(const std::vector<std::pair<int, int>>& pairs, const Positions& x, const Mirror& fallback,
                  MirrorFit fit) {
  if (pairs.size() < kMinFitPairs) return fallback;
  Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();
  for (const auto& [a, b] : pairs) from += point(x, a), to += point(x, b);
  from /= double(pairs.size()), to /= double(pairs.size());
  Mirror fitted = fallback;
  if (fit != MirrorFit::offset) {
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero(), spread = Eigen::Matrix3d::Zero();
    for (const auto& [a, b] : pairs) {
      h += (point(x, a) - from) * (point(x, b) - to).transpose();
      spread += (point(x, a) - from) * (point(x, a) - from).transpose();
    }
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector3d sizes = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(spread).eigenvalues();
    if (!(svd.singularValues()(1) > 1e-9 * svd.singularValues()(0))) return fallback;
    if (fit == MirrorFit::affine) {
      if (!(sizes(0) > 1e-9 * sizes(2))) return fallback;  // flat: Q is not determined
      fitted.q = h.transpose() * spread.inverse();
    } else {
      Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
      if ((svd.matrixV() * svd.matrixU().transpose()).determinant() > 0) d(2, 2) = -1;
      fitted.q = svd.matrixV() * d * svd.matrixU().transpose();
    }
  }
  fitted.c = to - fitted.q * from;
  return fitted;
}

std::vector<std::pair<int, int>> mapped_pairs(const std::vector<int>& partner) {
  std::vector<std::pair<int, int>> pairs;
  for (size_t v = 0; v < partner.size(); ++v)
    if (partner[v] >= 0) pairs.push_back({int(v), partner[v]});
  return pairs;
}

// Iterations of the closest-point refinement of a piece's mirror, and the most vertices it queries.
constexpr int kClosestPointIterations = 12;
constexpr size_t kClosestPointSamples = 2000;

// The mirror taking the vertices `from` onto the vertices `to`, refined by iterated closest
// points: a sample of `from` is paired with the vertices of `to` nearest their images, the pairs
// within twice their median distance are kept, and the best reflection is refitted to them. A
// piece that leans across the plane gets the tilted plane its seam lies on before any vertex is
// matched. Between two pieces only the offset is refitted: a sphere-like pair would let closest
// points turn the reflection at will.
Mirror refine_by_closest_points(const Positions& x, const std::vector<int>& from, const std::vector<int>& to,
                                Mirror mirror, MirrorFit fit) {
  Positions target(static_cast<Eigen::Index>(to.size()), 3);
  for (size_t i = 0; i < to.size(); ++i) target.row(static_cast<Eigen::Index>(i)) = x.row(to[i]);
  const NearestVertexGrid grid(target);
  const size_t step = std::max<size_t>(1, from.size() / kClosestPointSamples);
  for (int iteration = 0; iteration < kClosestPointIterations; ++iteration) {
    std::vector<std::pair<double, std::pair<int, int>>> pairs;
    for (size_t i = 0; i < from.size(); i += step) {
      const auto [k, d] = grid.nearest(mirror.image(point(x, from[i])));
      if (k >= 0) pairs.push_back({d, {from[i], to[k]}});
    }
    if (pairs.empty()) return mirror;
    std::nth_element(pairs.begin(), pairs.begin() + pairs.size() / 2, pairs.end());
    const double cut = 2 * pairs[pairs.size() / 2].first;
    std::vector<std::pair<int, int>> kept;
    for (const auto& [d, pair] : pairs)
      if (d <= cut) kept.push_back(pair);
    mirror = fit_mirror(kept, x, mirror, fit);
  }
  return mirror;
}

// Position of v in its 1-ring, or −1.
int ring_index(std::span<const int> ring, int v) {
  const auto it = std::find(ring.begin(), ring.end(), v);
  return it == ring.end() ? -1 : static_cast<int>(it - ring.begin());
}

// Partner of ring(v)[t] once ring(v)[i] ↔ ring(v')[j]: a reflection reverses the ring's order, so
// interior rings match with opposite rotation and boundary rings (which run from one boundary
// neighbour to the other) match end to end.
int mirrored_slot(int t, int i, int j, int k, bool boundary) {
  return boundary ? k - 1 - t : ((j - (t - i)) % k + k) % k;
}

// Breadth-first growth of a partner map from seeded pairs across ordered 1-rings. Every pair it
// assigns is recorded so that a trial growth can be undone.
class RingGrower {
 public:
  RingGrower(const Topology& t, std::vector<int>& partner) : t_(t), partner_(partner) {}

  // Seeds v ↔ v' with ring(v)[i] ↔ ring(v')[j]; false (nothing assigned) if either is taken.
  bool seed(int v, int vp, int i, int j) {
    if (partner_[v] != -1 || partner_[vp] != -1) return false;
    set(v, vp);
    queue_.push_back({v, vp, i, j});
    return true;
  }

  void grow() {
    while (!queue_.empty()) {
      const auto [v, vp, i, j] = queue_.front();
      queue_.pop_front();
      expand(v, vp, i, j);
    }
  }

  int conflicts() const { return conflicts_; }
  const std::vector<int>& assigned() const { return assigned_; }
  // Keeps everything grown so far (a later rollback no longer undoes it).
  void commit() {
    assigned_.clear();
    conflicts_ = 0;
  }
  void rollback() {
    for (int v : assigned_) partner_[v] = -1;
    assigned_.clear();
    conflicts_ = 0;
  }

 private:
  void set(int x, int y) {
    partner_[x] = y;
    partner_[y] = x;
    assigned_.push_back(x);
    if (y != x) assigned_.push_back(y);
  }

  void expand(int v, int vp, int i, int j) {
    const auto ring = t_.ring(v), ring_p = t_.ring(vp);
    const int k = static_cast<int>(ring.size());
    const bool boundary = t_.is_boundary_vertex(v);
    if (k != static_cast<int>(ring_p.size()) || boundary != t_.is_boundary_vertex(vp) ||
        (boundary && i + j != k - 1)) {
      ++conflicts_;
      return;
    }
    for (int t = 0; t < k; ++t) assign(ring[t], ring_p[mirrored_slot(t, i, j, k, boundary)], v, vp);
  }

  // x ↔ y, reached from the pair v ↔ v' (v is in ring(x), v' in ring(y)).
  void assign(int x, int y, int v, int vp) {
    if (partner_[x] == y) return;
    if (partner_[x] != -1 || partner_[y] != -1) {
      ++conflicts_;
      return;
    }
    set(x, y);
    queue_.push_back({x, y, ring_index(t_.ring(x), v), ring_index(t_.ring(y), vp)});
  }

  const Topology& t_;
  std::vector<int>& partner_;
  std::deque<std::array<int, 4>> queue_;
  std::vector<int> assigned_;
  int conflicts_ = 0;
};

// The slot j of ring(v') that best matches ring(v)[0] after reflection (boundary rings: the
// last slot, which is forced), or −1 if the rings cannot match.
int best_ring_alignment(const Topology& t, const Positions& x, const Mirror& mirror, int v, int vp) {
  const auto ring = t.ring(v), ring_p = t.ring(vp);
  const int k = static_cast<int>(ring.size());
  const bool boundary = t.is_boundary_vertex(v);
  if (k == 0 || k != static_cast<int>(ring_p.size()) || boundary != t.is_boundary_vertex(vp))
    return -1;
  if (boundary) return k - 1;
  int best = 0;
  double best_cost = INFINITY;
  for (int j = 0; j < k; ++j) {
    double cost = 0;
    for (int s = 0; s < k; ++s)
      cost += (mirror.image(point(x, ring[s])) - point(x, ring_p[mirrored_slot(s, 0, j, k, false)]))
                  .squaredNorm();
    if (cost < best_cost) best_cost = cost, best = j;
  }
  return best;
}

double mean_reflection_residual(const std::vector<int>& vertices, const std::vector<int>& partner,
                                const Positions& x, const Mirror& mirror) {
  double sum = 0;
  for (int v : vertices) sum += (mirror.image(point(x, v)) - point(x, partner[v])).squaredNorm();
  return vertices.empty() ? INFINITY : sum / vertices.size();
}

void seed_from_seam_edge(const Topology& t, std::vector<int>& partner, const std::array<int, 2>& edge) {
  const auto [a, b] = edge;
  const int n = t.num_vertices();
  const std::string where = "seam edge " + std::to_string(a) + "," + std::to_string(b);
  if (a < 0 || b < 0 || a >= n || b >= n || ring_index(t.ring(a), b) < 0)
    throw Error(where, "is not an edge of the mesh");
  RingGrower grower(t, partner);
  const int i = ring_index(t.ring(a), b);
  const int k = static_cast<int>(t.ring(a).size());
  const int j = t.is_boundary_vertex(a) ? k - 1 - i : i;
  grower.seed(a, a, i, j);
  grower.grow();
}

// Whether most of the pairs of a growth lie on opposite sides of the mirror. A map that pairs
// vertices on the same side is a symmetry of the mesh about some other plane (an arm along the
// plane's normal is symmetric about its own axis), not the one asked for.
bool crosses_the_mirror(const std::vector<int>& vertices, const std::vector<int>& partner,
                        const Positions& x, const Mirror& mirror, const SymmetryPlane& plane) {
  int pairs = 0, crossing = 0;
  for (int v : vertices) {
    if (partner[v] == v) continue;
    ++pairs;
    crossing += mirror.side(point(x, v), plane) * mirror.side(point(x, partner[v]), plane) < 0;
  }
  return 2 * crossing >= pairs;
}

// The vertices of each connected part, its face count, its centroid and its topological
// signature (vertex and face counts, sorted vertex degrees, sorted boundary loop lengths): mirror
// partners have equal signatures whatever their positions.
struct Parts {
  std::vector<std::vector<int>> vertices;
  std::vector<int> num_faces;
  std::vector<Eigen::Vector3d> centroid;
  std::vector<std::vector<int>> signature;
};

// Lengths of the boundary loops through each part's boundary vertices, per part, sorted. A loop
// is walked from each boundary vertex to the last neighbour of its ring (the next boundary vertex).
std::vector<std::vector<int>> boundary_loop_lengths(const Topology& t) {
  std::vector<std::vector<int>> loops(static_cast<size_t>(t.num_components()));
  std::vector<char> seen(static_cast<size_t>(t.num_vertices()), 0);
  for (int v = 0; v < t.num_vertices(); ++v) {
    if (!t.is_boundary_vertex(v) || seen[v]) continue;
    int length = 0;
    for (int u = v; u >= 0 && !seen[u] && t.is_boundary_vertex(u) && !t.ring(u).empty(); u = t.ring(u).back())
      seen[u] = 1, ++length;
    loops[t.component()[v]].push_back(length);
  }
  for (auto& l : loops) std::sort(l.begin(), l.end());
  return loops;
}

Parts connected_parts(const Topology& t, const Positions& x) {
  const int num_parts = t.num_components();
  Parts parts{std::vector<std::vector<int>>(num_parts), std::vector<int>(num_parts, 0),
              std::vector<Eigen::Vector3d>(num_parts, Eigen::Vector3d::Zero()), {}};
  for (int v = 0; v < t.num_vertices(); ++v) {
    parts.vertices[t.component()[v]].push_back(v);
    parts.centroid[t.component()[v]] += point(x, v);
  }
  for (int f = 0; f < t.num_faces(); ++f) ++parts.num_faces[t.component()[t.face(f)[0]]];
  for (int p = 0; p < num_parts; ++p) parts.centroid[p] /= static_cast<double>(parts.vertices[p].size());
  const std::vector<std::vector<int>> loops = boundary_loop_lengths(t);
  for (int p = 0; p < num_parts; ++p) {
    std::vector<int> sig{static_cast<int>(parts.vertices[p].size()), parts.num_faces[p]};
    std::vector<int> degrees;
    for (int v : parts.vertices[p]) degrees.push_back(static_cast<int>(t.ring(v).size()));
    std::sort(degrees.begin(), degrees.end());
    sig.insert(sig.end(), degrees.begin(), degrees.end());
    sig.push_back(-1);
    sig.insert(sig.end(), loops[p].begin(), loops[p].end());
    parts.signature.push_back(std::move(sig));
  }
  return parts;
}

// The vertex of `part` nearest to q among those whose ring can match v's (−1 if none).
int nearest_compatible(const Topology& t, const Positions& x, const std::vector<int>& part, int v,
                       const Eigen::Vector3d& q) {
  int best = -1;
  double best_d2 = INFINITY;
  for (int u : part) {
    if (t.ring(u).size() != t.ring(v).size() || t.is_boundary_vertex(u) != t.is_boundary_vertex(v))
      continue;
    const double d2 = (point(x, u) - q).squaredNorm();
    if (d2 < best_d2) best_d2 = d2, best = u;
  }
  return best;
}

// Candidate partner parts per part: the unmapped parts of the same topological signature whose
// centroids lie nearest to the mirror image of its centroid (bounds the work on meshes made of
// many identical pieces, such as hair cards).
constexpr size_t kCandidateParts = 8;
// Seeds tried per candidate part: a few vertices spread over the part, each paired with the
// nearest ring-compatible vertex to its mirror image in the candidate part.
constexpr int kSeedsPerPart = 4;
// Seeds by topology: up to this many vertices of the rarest ring size (and boundary flag) in a
// part, each tried against that many of the same kind in the candidate part (nearest to its
// image first) in every ring alignment.
constexpr size_t kRareSeeds = 4;

struct Trial {
  int conflicts;
  double residual;
  int v, vp, j;  // the seed: v ↔ vp with ring(v)[0] ↔ ring(vp)[j]
};

class PartMatcher {
 public:
  PartMatcher(const Topology& t, const Positions& x, const SymmetryPlane& plane, std::vector<int>& partner)
      : t_(t), x_(x), plane_(plane), mirror_(plane), seed_mirror_(plane), partner_(partner), parts_(connected_parts(t, x)),
        grower_(t, partner) {}

  // Maps every part not yet mapped onto itself or onto another part. The growth with the fewest
  // conflicts, then the smallest mirror residual, is kept: this picks the right one among the
  // ring-consistent maps that sphere-like parts (eyeballs) and identical parts (eyelash strips)
  // admit. Growths whose pairs do not cross the plane are symmetries about another plane. Parts
  // go largest first, and the mirror is refitted to the pairs mapped after each part.
  void run() {
    mirror_ = fit_mirror(mapped_pairs(partner_), x_, mirror_, MirrorFit::affine);  // a --seam-edge growth
    std::vector<int> order(static_cast<size_t>(t_.num_components()));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return parts_.vertices[a].size() > parts_.vertices[b].size(); });
    for (int p : order) {
      if (!unmapped(p)) continue;
      std::optional<Trial> best;
      for (int q : candidate_parts(p))
        for (const Trial& trial : trials(p, q))
          if (!best || std::tie(trial.conflicts, trial.residual) < std::tie(best->conflicts, best->residual))
            best = trial;
      if (!best) continue;
      grower_.seed(best->v, best->vp, 0, best->j);
      grower_.grow();
      grower_.commit();
      mirror_ = fit_mirror(mapped_pairs(partner_), x_, mirror_, MirrorFit::affine);
    }
  }

 private:
  bool unmapped(int part) const {
    const auto& vertices = parts_.vertices[part];
    return std::all_of(vertices.begin(), vertices.end(), [&](int v) { return partner_[v] == -1; });
  }

  std::vector<int> candidate_parts(int p) const {
    std::vector<std::pair<double, int>> by_distance;
    const Eigen::Vector3d image = mirror_.image(parts_.centroid[p]);
    for (int q = 0; q < t_.num_components(); ++q)
      if (parts_.signature[q] == parts_.signature[p] && unmapped(q))
        by_distance.push_back({(parts_.centroid[q] - image).squaredNorm(), q});
    std::sort(by_distance.begin(), by_distance.end());
    std::vector<int> candidates;
    for (size_t i = 0; i < by_distance.size() && i < kCandidateParts; ++i)
      candidates.push_back(by_distance[i].second);
    return candidates;
  }

  // Growths of part p onto part q from a few positional seeds and from p's rarest vertices, each
  // undone after it is scored.
  std::vector<Trial> trials(int p, int q) {
    std::vector<Trial> out;
    // Seeds come from the mirror moved to take p's centroid onto q's, then refined to lay p onto
    // q; growths are scored with the mirror of everything mapped so far, which tells identical
    // pieces apart.
    seed_mirror_ = mirror_;
    seed_mirror_.c += parts_.centroid[q] - mirror_.image(parts_.centroid[p]);
    seed_mirror_ = refine_by_closest_points(x_, parts_.vertices[p], parts_.vertices[q], seed_mirror_,
                                            p == q ? MirrorFit::reflection : MirrorFit::offset);
    const std::vector<int>& vertices = parts_.vertices[p];
    const size_t step = std::max<size_t>(1, vertices.size() / kSeedsPerPart);
    for (size_t s = 0; s < vertices.size(); s += step) {
      const int v = vertices[s];
      const int vp = nearest_compatible(t_, x_, parts_.vertices[q], v, seed_mirror_.image(point(x_, v)));
      const int j = vp < 0 ? -1 : best_ring_alignment(t_, x_, seed_mirror_, v, vp);
      if (j >= 0) try_seed(v, vp, j, out);
    }
    for (int v : rarest_vertices(p)) {
      const int k = static_cast<int>(t_.ring(v).size());
      for (int vp : nearest_of_kind(q, v, kRareSeeds))
        for (int j = t_.is_boundary_vertex(v) ? k - 1 : 0; j < k; ++j) try_seed(v, vp, j, out);
    }
    return out;
  }

  void try_seed(int v, int vp, int j, std::vector<Trial>& out) {
    grower_.seed(v, vp, 0, j);
    grower_.grow();
    if (crosses_the_mirror(grower_.assigned(), partner_, x_, mirror_, plane_))
      out.push_back({grower_.conflicts(), mean_reflection_residual(grower_.assigned(), partner_, x_, mirror_), v,
                     vp, j});
    grower_.rollback();
  }

  // Ring size and boundary flag, the kind of vertex a partner must be.
  int kind(int v) const { return 2 * static_cast<int>(t_.ring(v).size()) + t_.is_boundary_vertex(v); }

  // Up to kRareSeeds vertices of part p of the kind that p has fewest of.
  std::vector<int> rarest_vertices(int p) const {
    std::map<int, std::vector<int>> by_kind;
    for (int v : parts_.vertices[p])
      if (!t_.ring(v).empty()) by_kind[kind(v)].push_back(v);
    const std::vector<int>* rarest = nullptr;
    for (const auto& [k, members] : by_kind)
      if (!rarest || members.size() < rarest->size()) rarest = &members;
    if (!rarest) return {};
    return {rarest->begin(), rarest->begin() + static_cast<long>(std::min(kRareSeeds, rarest->size()))};
  }

  // The `count` vertices of part q of v's kind nearest v's image.
  std::vector<int> nearest_of_kind(int q, int v, size_t count) const {
    std::vector<std::pair<double, int>> by_distance;
    const Eigen::Vector3d image = seed_mirror_.image(point(x_, v));
    for (int u : parts_.vertices[q])
      if (kind(u) == kind(v)) by_distance.push_back({(point(x_, u) - image).squaredNorm(), u});
    count = std::min(count, by_distance.size());
    std::partial_sort(by_distance.begin(), by_distance.begin() + static_cast<long>(count), by_distance.end());
    std::vector<int> out;
    for (size_t i = 0; i < count; ++i) out.push_back(by_distance[i].second);
    return out;
  }

  const Topology& t_;
  const Positions& x_;
  const SymmetryPlane& plane_;
  Mirror mirror_;       // fitted to every pair mapped so far
  Mirror seed_mirror_;  // for the seeds of the current pair of parts
  std::vector<int>& partner_;
  const Parts parts_;
  RingGrower grower_;
};

// Drops the pairs whose rings do not map onto each other (conflicting evidence during growth).
void drop_inconsistent_pairs(const Topology& t, std::vector<int>& partner) {
  std::vector<int> bad;
  for (int v = 0; v < t.num_vertices(); ++v) {
    const int vp = partner[v];
    if (vp < 0) continue;
    const auto ring = t.ring(v), ring_p = t.ring(vp);
    const int k = static_cast<int>(ring.size());
    const bool boundary = t.is_boundary_vertex(v);
    bool ok = k == static_cast<int>(ring_p.size()) && boundary == t.is_boundary_vertex(vp);
    int i = -1, j = -1;
    for (int s = 0; ok && s < k; ++s) {
      const int mapped = partner[ring[s]];
      if (mapped < 0) continue;
      if (i < 0) {
        i = s, j = ring_index(ring_p, mapped);
        ok = j >= 0 && (!boundary || i + j == k - 1);
      } else {
        ok = ring_p[mirrored_slot(s, i, j, k, boundary)] == mapped;
      }
    }
    if (!ok) bad.push_back(v);
  }
  for (int v : bad) {
    if (partner[v] >= 0) partner[partner[v]] = -1;
    partner[v] = -1;
  }
}

std::vector<int> positional_partners(const Positions& x, const SymmetryPlane& plane, double tolerance) {
  const int n = static_cast<int>(x.rows());
  if (n == 0) return {};
  const NearestVertexGrid grid(x);
  std::vector<int> nearest(n, -1), partner(n, -1);
  for (int v = 0; v < n; ++v) {
    const auto [vp, d] = grid.nearest(plane.reflect(point(x, v)));
    if (d <= tolerance) nearest[v] = vp;
  }
  for (int v = 0; v < n; ++v)
    if (nearest[v] >= 0 && nearest[nearest[v]] == v) partner[v] = nearest[v];
  return partner;
}

// The face whose vertex set is the mirror of face f's, or −1.
int mirrored_face(const Topology& t, const std::vector<int>& partner, int f) {
  const auto face = t.face(f);
  std::vector<int> mapped;
  for (int v : face) {
    if (partner[v] < 0) return -1;
    mapped.push_back(partner[v]);
  }
  std::sort(mapped.begin(), mapped.end());
  for (int g : t.vertex_faces(partner[face[0]])) {
    if (t.face_size(g) != static_cast<int>(mapped.size())) continue;
    std::vector<int> other(t.face(g).begin(), t.face(g).end());
    std::sort(other.begin(), other.end());
    if (other == mapped) return g;
  }
  return -1;
}

std::vector<UnmatchedPiece> unmatched_pieces(const Topology& t, const std::vector<int>& partner) {
  std::vector<UnmatchedPiece> pieces(static_cast<size_t>(t.num_components()), {-1, 0, 0});
  for (int v = 0; v < t.num_vertices(); ++v) {
    UnmatchedPiece& piece = pieces[t.component()[v]];
    if (piece.first_vertex < 0) piece.first_vertex = v;
    ++piece.vertices;
    piece.unmatched += partner[v] < 0;
  }
  std::erase_if(pieces, [](const UnmatchedPiece& p) { return p.unmatched == 0; });
  std::stable_sort(pieces.begin(), pieces.end(),
                   [](const UnmatchedPiece& a, const UnmatchedPiece& b) { return a.unmatched > b.unmatched; });
  return pieces;
}

}  // namespace

SymmetryPlane parse_symmetry_plane(const std::string& text, const std::string& where) {
  SymmetryPlane plane;
  if (text == "x" || text == "y" || text == "z") {
    plane.normal = Eigen::Vector3d::Unit(text[0] - 'x');
    return plane;
  }
  std::array<double, 4> c{};
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf,%lf%c", &c[0], &c[1], &c[2], &c[3], &tail) != 4)
    throw Error(where, "plane '" + text + "' is not x, y, z or A,B,C,D");
  const Eigen::Vector3d n(c[0], c[1], c[2]);
  const double length = n.norm();
  if (!(length > 0) || !std::isfinite(length) || !std::isfinite(c[3]))
    throw Error(where, "plane '" + text + "' has no usable normal");
  plane.normal = n / length;
  plane.offset = c[3] / length;
  return plane;
}

SymmetryMatch parse_symmetry_match(const std::string& name, const std::string& where) {
  return parse_enum<SymmetryMatch>(name, kMatchNames, "symmetry match", where);
}

const char* symmetry_match_name(SymmetryMatch match) { return enum_name<SymmetryMatch>(match, kMatchNames); }

bool SymmetryMapOptions::operator==(const SymmetryMapOptions& o) const {
  return plane.normal == o.plane.normal && plane.offset == o.plane.offset && match == o.match &&
         tolerance == o.tolerance && seam_edge == o.seam_edge;
}

double SymmetryMap::matched_fraction() const {
  return vertex_partner.empty() ? 1.0 : 1.0 - double(num_unmatched) / vertex_partner.size();
}

SymmetryMap compute_symmetry_map(const Topology& topology, const Positions& rest,
                                 const SymmetryMapOptions& options) {
  const int n = topology.num_vertices();
  const double tolerance = options.tolerance * bounding_box_diagonal(rest);
  SymmetryMap map;
  map.match = options.match;
  if (options.match == SymmetryMatch::position) {
    map.vertex_partner = positional_partners(rest, options.plane, tolerance);
  } else {
    map.vertex_partner.assign(n, -1);
    if (options.seam_edge) seed_from_seam_edge(topology, map.vertex_partner, *options.seam_edge);
    PartMatcher(topology, rest, options.plane, map.vertex_partner).run();
    drop_inconsistent_pairs(topology, map.vertex_partner);
  }
  for (int v = 0; v < n; ++v) {
    if (map.vertex_partner[v] == v) ++map.num_seam;
    if (map.vertex_partner[v] < 0) map.unmatched.push_back(v);
  }
  map.num_unmatched = static_cast<int>(map.unmatched.size());
  map.unmatched_pieces = unmatched_pieces(topology, map.vertex_partner);
  map.face_partner.resize(topology.num_faces());
  for (int f = 0; f < topology.num_faces(); ++f)
    map.face_partner[f] = mirrored_face(topology, map.vertex_partner, f);
  return map;
}

void require_complete(const SymmetryMap& map, const std::string& where) {
  if (map.complete()) return;
  std::ostringstream s;
  s.precision(1);
  s << std::fixed << "is not mirror-symmetric by " << symmetry_match_name(map.match) << ": "
    << 100 * map.matched_fraction() << "% of the vertices matched ("
    << map.num_vertices() - map.num_unmatched << " of " << map.num_vertices() << ")";
  constexpr size_t kListed = 4;
  s << "; unmatched in " << map.unmatched_pieces.size() << (map.unmatched_pieces.size() == 1 ? " piece" : " pieces");
  for (size_t i = 0; i < map.unmatched_pieces.size() && i < kListed; ++i) {
    const UnmatchedPiece& p = map.unmatched_pieces[i];
    s << (i ? ", " : ": ") << "the piece of vertex " << p.first_vertex << " (" << p.unmatched << " of " << p.vertices
      << ")";
  }
  if (map.unmatched_pieces.size() > kListed) s << ", …";
  if (map.match == SymmetryMatch::topology)
    s << "; --seam-edge V1,V2 (an edge on a piece's seam) seeds that piece by topology alone, and --plane "
         "A,B,C,D moves the mirror the other seeds start from";
  else
    s << "; --by topology matches by connectivity instead, --plane A,B,C,D moves the mirror";
  throw Error(where, s.str());
}

const SymmetryMap& SymmetryMapCache::get(const TopologyPtr& topology, const Positions& rest,
                                         const SymmetryMapOptions& options) {
  if (!map_ || topology_ != topology || !(options_ == options) || rest_.rows() != rest.rows() ||
      rest_ != rest) {
    map_ = compute_symmetry_map(*topology, rest, options);
    topology_ = topology;
    rest_ = rest;
    options_ = options;
    ++num_computations_;
  }
  return *map_;
}

}  // namespace sk
