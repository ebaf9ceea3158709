#include "core/tools/symmetry/symmetry_ops.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/base/error.h"

namespace sk {
namespace {

// Right-handed frame (t, n×t, n) of v from its normal and the tangent part of the edge to r; false
// when either is degenerate.
bool vertex_frame(const Positions& x, const Positions& normals, int v, int r, Eigen::Matrix3d& frame) {
  const Eigen::Vector3d n = normals.row(v).transpose();
  const Eigen::Vector3d edge = (x.row(r) - x.row(v)).transpose();
  const Eigen::Vector3d t = edge - n.dot(edge) * n;
  if (n.squaredNorm() < 0.5 || !(t.norm() > 1e-12 * edge.norm())) return false;
  frame.col(0) = t.normalized();
  frame.col(2) = n;
  frame.col(1) = n.cross(frame.col(0));
  return true;
}

// The displacement map from v to its partner v': F(v', partner(r)) · diag(1, −1, 1) · F(v, r)ᵀ,
// which is the plane's reflection when the rest is symmetric; the reflection itself where a frame
// is degenerate.
Eigen::Matrix3d mirror_transform(const Topology& t, const Positions& x, const Positions& normals,
                                 const std::vector<int>& partner, const SymmetryPlane& plane, int v) {
  const auto ring = t.ring(v);
  Eigen::Matrix3d f, fp;
  if (ring.empty() || !vertex_frame(x, normals, v, ring[0], f) ||
      !vertex_frame(x, normals, partner[v], partner[ring[0]], fp))
    return plane.reflection();
  return fp * Eigen::Vector3d(1, -1, 1).asDiagonal() * f.transpose();
}

// Frames are taken on a smoothed copy of the rest so that noise in the rest (a scan) does not turn
// them; uniform Laplacian smoothing commutes with the mirror map, so a symmetric rest stays
// symmetric.
constexpr int kFrameSmoothingSweeps = 10;

Positions smoothed(const Topology& t, const Positions& x) {
  Positions current = x, next = x;
  for (int sweep = 0; sweep < kFrameSmoothingSweeps; ++sweep) {
    for (int v = 0; v < t.num_vertices(); ++v) {
      const auto ring = t.ring(v);
      if (ring.empty()) continue;
      Eigen::RowVector3d mean = Eigen::RowVector3d::Zero();
      for (int u : ring) mean += current.row(u);
      next.row(v) = 0.5 * (current.row(v) + mean / static_cast<double>(ring.size()));
    }
    std::swap(current, next);
  }
  return current;
}

double smoothstep(double s) {
  const double u = std::clamp(s, 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

// What combine_sculpts makes of one coordinate given by two sculpts a then b.
double combined(double rest, double a, double b) {
  if (a == rest) return b;
  if (b == rest) return a;
  return a + (b - rest);
}

// Whether a + b is a double, i.e. rounds to itself (TwoSum's error term is zero).
bool adds_exactly(double a, double b) {
  const double sum = a + b, b_part = sum - a, a_part = sum - b_part;
  return (a - a_part) + (b - b_part) == 0;
}

bool is_float(double x) { return static_cast<double>(static_cast<float>(x)) == x; }

// Below this fraction of the rest, a float share may be too small to add to the rest exactly in
// doubles; it is also far below the float resolution (2⁻²⁴) of the position a glTF file holds.
constexpr double kNegligibleShare = 0x1p-27;

// Halves (left, right) of one coordinate that combine to `whole` exactly by construction: the
// displacement d = whole − rest (when exact) is shared by split_displacement, and each half is
// rest + share. When both additions are exact, combined(rest, left, right) evaluates
// left + (right − rest) = (rest + L) + R with right − rest = R exactly and the real sum
// rest + L + R = whole a double, so it returns whole bit for bit.
// On a float rest with a float displacement (a glTF document) the shares are taken in float, so
// they are the float deltas the file stores (gltf_write stores a displacement over a float rest
// as it is). Two floats add exactly in doubles unless one is below 2⁻²⁷ of the other; a share that
// small is moved onto the other half. False when the halves cannot be held exactly: a double rest
// with bits finer than the halves' grid (e.g. rest −2.12388, whole −1.97969, w = ½: every double
// near the halves' −2.05 is a multiple of 2⁻⁵¹, whole is an odd multiple of 2⁻⁵², so no pair of
// doubles near the smooth shares sums to it).
bool exact_halves(double rest, double whole, double w, double& left, double& right) {
  const double d = whole - rest;
  if (!adds_exactly(whole, -rest)) return false;
  std::array<double, 2> shares;
  if (is_float(rest) && is_float(d)) {
    const auto f = split_displacement<float>(static_cast<float>(d), static_cast<float>(w));
    shares = {f[0], f[1]};
    const double negligible = kNegligibleShare * std::abs(rest);
    if (!adds_exactly(rest, shares[0]) && std::abs(shares[0]) < negligible) shares = {0.0, d};
    if (!adds_exactly(rest, shares[1]) && std::abs(shares[1]) < negligible) shares = {d, 0.0};
  } else {
    shares = split_displacement<double>(d, w);
  }
  if (!adds_exactly(rest, shares[0]) || !adds_exactly(rest, shares[1])) return false;
  left = rest + shares[0];
  right = rest + shares[1];
  return true;
}

// The right half's coordinate that combines with `left` to exactly `whole`, searched among the
// doubles next to the rounded estimate; NaN when none does. None can when the halves lie on a
// coarser grid of doubles than `whole` (the coordinate moves towards zero from a larger rest) or
// on one whose rounding tie goes the wrong way (rest and halves in different binades).
double exact_complement(double rest, double whole, double left) {
  const double estimate = rest + (whole - left);
  double up = estimate, down = estimate;
  for (int step = 0; step < 8; ++step) {
    if (combined(rest, left, up) == whole) return up;
    if (combined(rest, left, down) == whole) return down;
    up = std::nextafter(up, INFINITY);
    down = std::nextafter(down, -INFINITY);
  }
  return NAN;
}

}  // namespace

double default_split_width(const Positions& rest, const SymmetryPlane& plane) {
  const Eigen::VectorXd s = rest * plane.normal;
  return symmetry_settings::split_width_fraction * (s.maxCoeff() - s.minCoeff());
}

MirrorSide parse_mirror_side(const std::string& text, const std::string& where) {
  if (text == "+") return MirrorSide::positive;
  if (text == "-") return MirrorSide::negative;
  throw Error(where, "side '" + text + "' is not + or -");
}

SymmetryOps::SymmetryOps(const Topology& topology, const Positions& rest, const SymmetryMap& map,
                         const SymmetryPlane& plane, const std::string& where)
    : rest_(rest), partner_(map.vertex_partner) {
  require_complete(map, where);
  const int n = topology.num_vertices();
  const Positions frame_shape = smoothed(topology, rest);
  const Positions normals = vertex_normals(topology, frame_shape);
  signed_distance_.resize(n);
  transforms_.resize(n);
  for (int v = 0; v < n; ++v) {
    signed_distance_[v] = plane.signed_distance(rest.row(v).transpose());
    const int vp = partner_[v];
    if (vp < v) continue;  // each pair once, from its lower vertex
    transforms_[v] = mirror_transform(topology, frame_shape, normals, partner_, plane, v);
    if (vp != v) transforms_[vp] = transforms_[v].transpose();  // a seam vertex's is symmetric
  }
}

Positions SymmetryOps::flip(const Positions& sculpt) const {
  Positions out(rest_.rows(), 3);
  for (int v = 0; v < rest_.rows(); ++v) {
    const int vp = partner_[v];
    out.row(vp) = rest_.row(vp) + (transforms_[v] * (sculpt.row(v) - rest_.row(v)).transpose()).transpose();
  }
  return out;
}

Positions SymmetryOps::mirror(const Positions& sculpt, MirrorSide keep) const {
  Positions out = sculpt;
  const double sign = keep == MirrorSide::positive ? 1 : -1;
  for (int v = 0; v < rest_.rows(); ++v) {
    const int vp = partner_[v];
    const Eigen::Vector3d d = (sculpt.row(v) - rest_.row(v)).transpose();
    if (vp == v) {
      out.row(v) = rest_.row(v) + (0.5 * (d + transforms_[v] * d)).transpose();
    } else if (sign * signed_distance_[v] > sign * signed_distance_[vp] ||
               (signed_distance_[v] == signed_distance_[vp] && v < vp)) {
      out.row(vp) = rest_.row(vp) + (transforms_[v] * d).transpose();
    }
  }
  return out;
}

double SymmetryOps::left_weight(int v, double width) const {
  const double s = signed_distance_[v];
  if (width <= 0) return s > 0 ? 1.0 : s < 0 ? 0.0 : 0.5;
  return smoothstep(s / width + 0.5);
}

SplitSculpt SymmetryOps::split(const Positions& sculpt, double width) const {
  SplitSculpt halves{rest_, rest_, 0};
  for (int v = 0; v < rest_.rows(); ++v) {
    const double w = left_weight(v, width);
    for (int c = 0; c < 3; ++c) {
      const double rest = rest_(v, c), whole = sculpt(v, c);
      double& left = halves.left(v, c);
      double& right = halves.right(v, c);
      if (whole == rest || exact_halves(rest, whole, w, left, right)) continue;
      // A double rest whose bits the halves cannot carry: the nearest pair that combines exactly.
      left = w == 1 ? whole : rest + w * (whole - rest);
      right = exact_complement(rest, whole, left);
      if (std::isnan(right)) {
        ++halves.num_inexact;
        right = rest + (whole - left);
      }
    }
  }
  return halves;
}

PartMask mirror_scope(const std::vector<Part>& parts, const PartMask& carrying, const SymmetryMap& map) {
  const std::vector<int> part_of = vertex_parts(parts, map.num_vertices());
  PartMask scope = carrying;
  for (int v = 0; v < map.num_vertices(); ++v) {
    const int p = part_of[static_cast<size_t>(v)], partner = map.vertex_partner[static_cast<size_t>(v)];
    if (p >= 0 && carrying[static_cast<size_t>(p)] && partner >= 0 && part_of[static_cast<size_t>(partner)] >= 0)
      scope[static_cast<size_t>(part_of[static_cast<size_t>(partner)])] = true;
  }
  return whole_meshes(parts, scope);
}

Positions combine_sculpts(const Positions& rest, const std::vector<const Positions*>& sculpts) {
  Positions out = rest;
  for (int v = 0; v < rest.rows(); ++v)
    for (int c = 0; c < 3; ++c) {
      double& acc = out(v, c);
      for (const Positions* s : sculpts) acc = combined(rest(v, c), acc, (*s)(v, c));
    }
  return out;
}

std::string flipped_sculpt_name(const std::string& name) {
  static const std::array<std::array<const char*, 2>, 2> suffixes{{{"_L", "_R"}, {".L", ".R"}}};
  for (const auto& pair : suffixes)
    for (int side = 0; side < 2; ++side) {
      const std::string from = pair[side];
      if (name.size() > from.size() && name.ends_with(from))
        return name.substr(0, name.size() - from.size()) + pair[1 - side];
    }
  static const std::array<std::array<const char*, 2>, 2> words{{{"Left", "Right"}, {"left", "right"}}};
  std::string out;
  bool swapped = false;
  for (size_t i = 0; i < name.size();) {
    bool matched = false;
    for (const auto& pair : words)
      for (int side = 0; side < 2 && !matched; ++side)
        if (name.compare(i, std::strlen(pair[side]), pair[side]) == 0) {
          out += pair[1 - side];
          i += std::strlen(pair[side]);
          matched = swapped = true;
        }
    if (!matched) out += name[i++];
  }
  return swapped ? out : "";
}

std::array<std::string, 2> split_sculpt_names(const std::string& name) { return {name + "_L", name + "_R"}; }

std::string combined_sculpt_name(const std::string& first) {
  for (const char* side : {"_L", "_R", ".L", ".R"})
    if (first.size() > 2 && first.ends_with(side)) return first.substr(0, first.size() - 2);
  return first + "_combined";
}

}  // namespace sk
