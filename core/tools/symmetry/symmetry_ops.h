// Sculpt-level symmetry operations on a complete symmetry map: flip (make the other side's
// version), mirror (copy one side onto the other), split into _L/_R with a smooth falloff, and
// combine (sum of sculpts).
//
// Displacements are carried across through each vertex's local frame rather than world space:
// the frame of v is (t, n×t, n) with n the vertex normal and t the edge to v's first ring
// neighbour r projected on the tangent plane, both on a lightly smoothed copy of the rest; the
// frame of the partner v' is built the same way on the edge to r's partner. On a mirror-symmetric
// rest this is the world reflection; on an asymmetric rest it keeps the sculpt's shape relative to
// the surface.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/mesh/parts.h"
#include "core/tools/symmetry/symmetry_map.h"

namespace sk {

enum class MirrorSide { positive, negative };
// "+" or "-"; throws sk::Error(where, …) otherwise.
MirrorSide parse_mirror_side(const std::string& text, const std::string& where);

struct SplitSculpt {
  Positions left;   // the positive side (character's left): rest past the band on the other side
  Positions right;  // the negative side
  // Coordinates whose shares cannot both be held as rest + share in doubles (a rest with bits
  // finer than the halves' resolution: double rests, e.g. from OBJ text); they keep their smooth
  // shares and combine to within an ulp of the sculpt. Always 0 on a float rest (glTF).
  int num_inexact = 0;
};

// Shares (left, right) of a displacement d for a left weight w in [0, 1], in T arithmetic:
// left + right == d exactly, both lie between 0 and d, left is w·d up to rounding, left is 0 at
// w = 0 and d at w = 1.
//
// Proof. Rounding is monotone and d/2, d are representable (below the normal range, subtraction
// is exact anyway). If w >= 1/2: L = fl(w·d) lies in [d/2, d], so d − L is exact by Sterbenz
// (L <= d <= 2L) and R = fl(d − L) = d − L. Else P = fl(w·d) lies in [0, d/2], d − P in [d/2, d],
// so R = fl(d − P) lies in [d/2, d] and L = fl(d − R) = d − R exactly, again by Sterbenz.
// In both cases L + R = d as real numbers, so their sum rounds to d in T or any wider type. (A
// compiler fusing d − w·d into one rounding keeps R in [d/2, d]; L, used twice, is never fused.)
template <class T>
std::array<T, 2> split_displacement(T d, T w) {
  if (w >= T(0.5)) {
    const T left = w * d;
    return {left, d - left};
  }
  const T right = d - w * d;
  return {d - right, right};
}

// The split falloff width when none is given: symmetry_settings::split_width_fraction of the
// rest's extent across the plane. Inputs: rest (n×3), the plane.
double default_split_width(const Positions& rest, const SymmetryPlane& plane);

class SymmetryOps {
 public:
  // Precompute. Inputs: topology and rest (n×3) of the character, its map (must be complete),
  // the plane. Throws sk::Error(where, …) with the matched fraction when the map is incomplete.
  SymmetryOps(const Topology& topology, const Positions& rest, const SymmetryMap& map,
              const SymmetryPlane& plane, const std::string& where);

  // Inputs: a full-position sculpt (n×3). Outputs: a new full-position sculpt (n×3).
  // The other side's version: vertex v's displacement lands on its partner.
  Positions flip(const Positions& sculpt) const;
  // Symmetric: the kept side unchanged, its displacements copied onto the other side, seam
  // vertices get the symmetric half of their displacement.
  Positions mirror(const Positions& sculpt, MirrorSide keep) const;
  // Left and right halves: weight w(s) = smoothstep(s / width + ½) of the rest's signed distance s
  // to the plane (a hard cut at width 0), each coordinate's displacement shared by
  // split_displacement (in float where rest and displacement are floats, as read from glTF, so
  // the shares are what a glTF file stores). combine_sculpts(rest, {left, right}) gives `sculpt`
  // back bit for bit except on the num_inexact coordinates; each half is exactly the rest past
  // the band |s| > width/2 on the other side.
  SplitSculpt split(const Positions& sculpt, double width) const;

  // Weight of the left half at vertex v for a band of this width.
  double left_weight(int v, double width) const;
  // Maps a displacement at v to the displacement at partner(v) (orthogonal, determinant −1).
  const Eigen::Matrix3d& transform(int v) const { return transforms_[v]; }
  int partner(int v) const { return partner_[v]; }

 private:
  Positions rest_;
  std::vector<int> partner_;
  std::vector<double> signed_distance_;
  std::vector<Eigen::Matrix3d> transforms_;
};

// The parts a symmetry operation on a sculpt may change: the `carrying` parts and the parts of
// their vertices' partners, widened to whole meshes. Inputs: parts, a mask over them, the map.
PartMask mirror_scope(const std::vector<Part>& parts, const PartMask& carrying, const SymmetryMap& map);

// Sum of sculpts: rest plus every sculpt's displacement. Per coordinate, sculpts that leave it at
// rest add nothing and the first one that moves it is taken as it is, so that a coordinate moved by
// one sculpt only is reproduced exactly. Inputs: rest (n×3), sculpts (each n×3, in order).
Positions combine_sculpts(const Positions& rest, const std::vector<const Positions*>& sculpts);

// The name of the other side's version: swaps _L/_R and .L/.R suffixes, or Left/Right and
// left/right anywhere; "" when the name follows none of these.
std::string flipped_sculpt_name(const std::string& name);
// name_L and name_R.
std::array<std::string, 2> split_sculpt_names(const std::string& name);
// The name of a combination that starts with `first`: first without its _L/_R or .L/.R suffix
// (smile_L → smile), else first + "_combined".
std::string combined_sculpt_name(const std::string& first);

}  // namespace sk
