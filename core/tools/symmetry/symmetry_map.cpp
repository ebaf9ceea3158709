#include "core/tools/symmetry/symmetry_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <numeric>
#include <sstream>
#include <tuple>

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
int best_ring_alignment(const Topology& t, const Positions& x, const SymmetryPlane& plane, int v,
                        int vp) {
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
      cost += (plane.reflect(point(x, ring[s])) - point(x, ring_p[mirrored_slot(s, 0, j, k, false)]))
                  .squaredNorm();
    if (cost < best_cost) best_cost = cost, best = j;
  }
  return best;
}

double mean_reflection_residual(const std::vector<int>& vertices, const std::vector<int>& partner,
                                const Positions& x, const SymmetryPlane& plane) {
  double sum = 0;
  for (int v : vertices) sum += (plane.reflect(point(x, v)) - point(x, partner[v])).squaredNorm();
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

// Whether most of the pairs of a growth lie on opposite sides of the plane. A map that pairs
// vertices on the same side is a symmetry of the mesh about some other plane (an arm along the
// plane's normal is symmetric about its own axis), not the one asked for.
bool crosses_the_plane(const std::vector<int>& vertices, const std::vector<int>& partner,
                       const Positions& x, const SymmetryPlane& plane) {
  int pairs = 0, crossing = 0;
  for (int v : vertices) {
    if (partner[v] == v) continue;
    ++pairs;
    crossing += plane.signed_distance(point(x, v)) * plane.signed_distance(point(x, partner[v])) < 0;
  }
  return 2 * crossing >= pairs;
}

// The vertices of each connected part, its face count and its centroid.
struct Parts {
  std::vector<std::vector<int>> vertices;
  std::vector<int> num_faces;
  std::vector<Eigen::Vector3d> centroid;
};

Parts connected_parts(const Topology& t, const Positions& x) {
  const int num_parts = t.num_components();
  Parts parts{std::vector<std::vector<int>>(num_parts), std::vector<int>(num_parts, 0),
              std::vector<Eigen::Vector3d>(num_parts, Eigen::Vector3d::Zero())};
  for (int v = 0; v < t.num_vertices(); ++v) {
    parts.vertices[t.component()[v]].push_back(v);
    parts.centroid[t.component()[v]] += point(x, v);
  }
  for (int f = 0; f < t.num_faces(); ++f) ++parts.num_faces[t.component()[t.face(f)[0]]];
  for (int p = 0; p < num_parts; ++p) parts.centroid[p] /= static_cast<double>(parts.vertices[p].size());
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

// Candidate partner parts per part: the unmapped parts of the same vertex and face counts whose
// centroids lie nearest to the mirror image of its centroid (bounds the work on meshes made of
// many identical pieces, such as hair cards).
constexpr size_t kCandidateParts = 8;
// Seeds tried per candidate part: a few vertices spread over the part, each paired with the
// nearest ring-compatible vertex to its mirror image in the candidate part.
constexpr int kSeedsPerPart = 4;

struct Trial {
  int conflicts;
  double residual;
  int v, vp, j;  // the seed: v ↔ vp with ring(v)[0] ↔ ring(vp)[j]
};

class PartMatcher {
 public:
  PartMatcher(const Topology& t, const Positions& x, const SymmetryPlane& plane, std::vector<int>& partner)
      : t_(t), x_(x), plane_(plane), partner_(partner), parts_(connected_parts(t, x)), grower_(t, partner) {}

  // Maps every part not yet mapped onto itself or onto another part. The growth with the fewest
  // conflicts, then the smallest mirror residual, is kept: this picks the right one among the
  // ring-consistent maps that sphere-like parts (eyeballs) and identical parts (eyelash strips)
  // admit. Growths whose pairs do not cross the plane are symmetries about another plane.
  void run() {
    for (int p = 0; p < t_.num_components(); ++p) {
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
    }
  }

 private:
  bool unmapped(int part) const {
    const auto& vertices = parts_.vertices[part];
    return std::all_of(vertices.begin(), vertices.end(), [&](int v) { return partner_[v] == -1; });
  }

  std::vector<int> candidate_parts(int p) const {
    std::vector<std::pair<double, int>> by_distance;
    const Eigen::Vector3d image = plane_.reflect(parts_.centroid[p]);
    for (int q = 0; q < t_.num_components(); ++q)
      if (parts_.vertices[q].size() == parts_.vertices[p].size() &&
          parts_.num_faces[q] == parts_.num_faces[p] && unmapped(q))
        by_distance.push_back({(parts_.centroid[q] - image).squaredNorm(), q});
    std::sort(by_distance.begin(), by_distance.end());
    std::vector<int> candidates;
    for (size_t i = 0; i < by_distance.size() && i < kCandidateParts; ++i)
      candidates.push_back(by_distance[i].second);
    return candidates;
  }

  // Growths of part p onto part q from a few seeds, each undone after it is scored.
  std::vector<Trial> trials(int p, int q) {
    std::vector<Trial> out;
    const std::vector<int>& vertices = parts_.vertices[p];
    const size_t step = std::max<size_t>(1, vertices.size() / kSeedsPerPart);
    for (size_t s = 0; s < vertices.size(); s += step) {
      const int v = vertices[s];
      const int vp = nearest_compatible(t_, x_, parts_.vertices[q], v, plane_.reflect(point(x_, v)));
      const int j = vp < 0 ? -1 : best_ring_alignment(t_, x_, plane_, v, vp);
      if (j < 0) continue;
      grower_.seed(v, vp, 0, j);
      grower_.grow();
      if (crosses_the_plane(grower_.assigned(), partner_, x_, plane_))
        out.push_back({grower_.conflicts(), mean_reflection_residual(grower_.assigned(), partner_, x_, plane_),
                       v, vp, j});
      grower_.rollback();
    }
    return out;
  }

  const Topology& t_;
  const Positions& x_;
  const SymmetryPlane& plane_;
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
