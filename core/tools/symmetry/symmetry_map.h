// Mirror symmetry of a character: each vertex's and face's partner across a plane, found either by
// position (reflect and look up within a tolerance) or by topology (seeded by position or a given
// seam edge, then grown across the mesh by matching ordered 1-rings, as in Blender's topology
// mirror), so that rests whose positions are not symmetric still map every vertex.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/tools/symmetry/symmetry_settings.h"
#include "core/mesh/mesh.h"

namespace sk {

// The plane n·x + offset = 0 with unit normal n. The positive side (n·x + offset > 0) is the
// character's left in the _L/_R conventions.
struct SymmetryPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();
  double offset = 0;

  double signed_distance(const Eigen::Vector3d& x) const { return normal.dot(x) + offset; }
  Eigen::Vector3d reflect(const Eigen::Vector3d& x) const {
    return x - 2 * signed_distance(x) * normal;
  }
  // The linear part of the reflection, I − 2nnᵀ.
  Eigen::Matrix3d reflection() const {
    return Eigen::Matrix3d::Identity() - 2 * normal * normal.transpose();
  }
};

// "x", "y", "z" (planes through the origin) or "A,B,C,D" for Ax + By + Cz + D = 0. Throws
// sk::Error(where, …) on anything else or a zero normal.
SymmetryPlane parse_symmetry_plane(const std::string& text, const std::string& where);

// Defaults and ranges: symmetry_settings.h (kSymmetrySettings).
struct SymmetryMapOptions {
  SymmetryPlane plane;
  SymmetryMatch match = static_cast<SymmetryMatch>(symmetry_settings::by.fallback);
  // Position matching accepts a partner within tolerance × bounding-box diagonal of the mirror
  // image; topology matching uses the same tolerance to tell seam vertices from the rest.
  double tolerance = symmetry_settings::tolerance.fallback;
  // Topology only: an edge whose two vertices lie on the seam (each maps to itself). It seeds
  // its connected part instead of the positional seed.
  std::optional<std::array<int, 2>> seam_edge;

  bool operator==(const SymmetryMapOptions& o) const;
};

// A connected piece of the mesh that the map left (partly) unmatched.
struct UnmatchedPiece {
  int first_vertex = 0;  // its lowest vertex index
  int vertices = 0, unmatched = 0;
};

struct SymmetryMap {
  SymmetryMatch match = SymmetryMatch::topology;  // how it was found
  std::vector<int> vertex_partner;  // per vertex: its mirror vertex, itself on the seam, −1 unmatched
  std::vector<int> face_partner;    // per face: the face on the mirrored vertices, or −1
  int num_seam = 0;                 // vertices that map to themselves
  int num_unmatched = 0;            // vertices with partner −1
  std::vector<int> unmatched;       // their indices, ascending
  std::vector<UnmatchedPiece> unmatched_pieces;  // the pieces they lie in, most unmatched first

  int num_vertices() const { return static_cast<int>(vertex_partner.size()); }
  double matched_fraction() const;
  bool complete() const { return num_unmatched == 0; }
};

// Inputs: the mesh (n vertices) and its rest positions (n×3), options. Output: the map; vertices
// that find no partner are listed as unmatched (never an error here).
SymmetryMap compute_symmetry_map(const Topology& topology, const Positions& rest,
                                 const SymmetryMapOptions& options);

// Throws sk::Error(where, …) when the map leaves a vertex unmatched, stating the matched fraction,
// the pieces that failed and what --seam-edge and --plane would change.
void require_complete(const SymmetryMap& map, const std::string& where);

// One document's map, computed on first use and reused while the mesh, rest and options stay
// the same (the app asks for it on every flip/mirror/split).
class SymmetryMapCache {
 public:
  const SymmetryMap& get(const TopologyPtr& topology, const Positions& rest,
                         const SymmetryMapOptions& options);
  int num_computations() const { return num_computations_; }

 private:
  TopologyPtr topology_;
  Positions rest_;
  SymmetryMapOptions options_;
  std::optional<SymmetryMap> map_;
  int num_computations_ = 0;
};

}  // namespace sk
