// Editing operations on vertex selections (weights in [0, 1]) used by the app's brush and menus.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "mesh.h"
#include "selection.h"

namespace sk {

enum class Falloff { smooth, linear, constant };
enum class BrushMode { add, subtract, smooth };

struct BrushDab {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // world-space point on the surface
  double radius = 1.0;                               // world-space radius
  double strength = 1.0;                             // 0–1
  Falloff falloff = Falloff::smooth;
  BrushMode mode = BrushMode::add;
};

// Brush weight at normalised distance d = |x − centre| / radius (1 at d = 0, 0 for d ≥ 1).
double falloff_weight(Falloff falloff, double d);

// Applies one dab to `weights` (vertices within radius of the centre in `positions`). add raises
// weights towards 1 by strength·falloff, subtract lowers towards 0, smooth averages with the 1-ring.
// With a mirror map (see mirror_map) the dab is applied symmetrically. Returns the indices whose
// weight changed (ascending), so callers can update incrementally.
std::vector<int> apply_dab(VertexWeights& weights, const Topology& topology,
                           const Positions& positions, const BrushDab& dab,
                           const std::vector<int>* mirror = nullptr);

void grow_selection(VertexWeights& weights, const Topology& topology);    // +1 ring, weight 1
void shrink_selection(VertexWeights& weights, const Topology& topology);  // −1 ring
void invert_selection(VertexWeights& weights);                            // w → 1 − w
// Selects (weight 1) every vertex of the connected component containing `seed`.
void select_connected(VertexWeights& weights, const Topology& topology, int seed);

// For each vertex, the vertex at its mirror image across the plane x_axis = 0 of the REST shape
// (axis 0/1/2), matched within `tolerance` (absolute); −1 where none is close enough.
std::vector<int> mirror_map(const Positions& rest, int axis, double tolerance);

}  // namespace sk
