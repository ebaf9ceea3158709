// Editing operations on vertex selections (weights in [0, 1]) used by the app's brush and menus.
// "Selected" means weight > 0, as everywhere in the core. Size mismatches and out-of-range
// arguments throw sk::Error naming the operation.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/selection.h"

namespace sk {

enum class Falloff { smooth, linear, constant };
enum class BrushMode { add, subtract, smooth };

struct BrushDab {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // world-space point on the surface
  double radius = 1.0;                               // world-space radius
  double strength = 1.0;                             // 0–1 (clamped)
  Falloff falloff = Falloff::smooth;
  BrushMode mode = BrushMode::add;
};

// Brush weight at normalised distance d = |x − centre| / radius (1 at d = 0, 0 for d ≥ 1):
// smooth = 1 − 3d² + 2d³ (zero slope at both ends), linear = 1 − d, constant = 1.
double falloff_weight(Falloff falloff, double d);
// "smooth", "linear", "constant".
const char* falloff_name(Falloff falloff);

// Applies one dab to `weights` (vertices strictly within radius of the centre in `positions`, the
// shape being painted). With s = strength·falloff at the vertex: add sets w ← min(1, w + s),
// subtract w ← max(0, w − s) (so a subtract dab undoes the same add dab exactly), smooth
// w ← w + s·(mean of the 1-ring weights − w), all computed from the weights before the dab.
// With a mirror map (see mirror_map) every touched vertex's mirror partner gets the same s (the
// larger of the two when both are inside), so a symmetric selection stays symmetric. Returns the
// indices whose weight changed (ascending), so callers can update incrementally. Cost: one pass
// over the vertices plus the touched ones.
std::vector<int> apply_dab(VertexWeights& weights, const Topology& topology,
                           const Positions& positions, const BrushDab& dab,
                           const std::vector<int>* mirror = nullptr);

// +1 ring: unselected vertices with a selected polygon-edge neighbour get weight 1 (selected
// weights are kept).
void grow_selection(VertexWeights& weights, const Topology& topology);
// −1 ring: selected vertices with an unselected polygon-edge neighbour get weight 0. On a hard
// selection, shrink after grow restores it wherever the patch has no one-vertex-wide gaps.
void shrink_selection(VertexWeights& weights, const Topology& topology);
void invert_selection(VertexWeights& weights);  // w → 1 − w
// Selects (weight 1) every vertex of the connected component containing `seed`; other weights
// are kept.
void select_connected(VertexWeights& weights, const Topology& topology, int seed);

// For each vertex, the vertex at its mirror image across the plane x_axis = 0 of the REST shape
// (axis 0/1/2), matched within `tolerance` (absolute, > 0); −1 where none is close enough.
// Only mutual nearest matches are kept, so the map is an involution (map[map[v]] = v); vertices
// on the plane map to themselves. Sorted-grid search: O(n log n) when the tolerance is below the
// vertex spacing (see bench Select/MirrorMap), growing with the vertices per tolerance cube.
std::vector<int> mirror_map(const Positions& rest, int axis, double tolerance);

}  // namespace sk
