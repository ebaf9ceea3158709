// Decal maps and span-aware weights of Patch-Based Surface Relaxation (de Goes et al. 2018).
//
// The talk is not public in full; this formulation is reconstructed from Pixar's patent
// US10740968B2 abstract and public re-implementations.
// A decal map flattens a vertex's ordered 1-ring to 2-D keeping edge lengths and rescaling the
// angles between consecutive spokes to sum to 2π (π at boundary vertices, whose ring runs from one
// boundary neighbour to the other). Span-aware weights measure, in each spoke's orthonormal frame,
// how far the other spokes reach backwards and sideways; on a quad stencil they reduce to the
// average of the two 1-D linear interpolations across the vertex, so the modelled span layout
// satisfies Σ w u = 0 (is a fixed point of in-plane relaxation).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/mesh/mesh.h"

namespace sk {

struct DecalMap {
  std::vector<Eigen::Vector2d> spokes;  // u_k, one per ring(v) neighbour, in ring order
  // True when the ring cannot be flattened (valence < 2, a zero-length spoke, all spokes parallel
  // and the angle sum vanishes, non-finite input); spokes are then evenly spaced at the edge
  // lengths and span_aware_weights() falls back to uniform weights.
  bool degenerate = false;
};

// Inputs: the n spoke vectors of a 1-ring in ring order; closed for an interior vertex. Output:
// spokes[k] = |edges[k]| at the accumulated angle, the angles between consecutive spokes rescaled
// to sum to 2π (closed) or π. Returns false, spokes unspecified, when n < 2 or the angles sum to
// (almost) zero. spokes may not alias edges.
bool flatten_ring(const Eigen::Vector3d* edges, int n, bool closed, Eigen::Vector2d* spokes);

// Inputs: topology, positions, vertex v. Output: v's 1-ring flattened as described above.
DecalMap decal_map(const Topology& topology, const Positions& x, int v);

// Inputs: a decal map. Output: one weight per spoke, non-negative, summing to 1:
//   w̃_k = |min_{m≠k} t·u_m| · (max_{m≠k} t⊥·u_m − min_{m≠k} t⊥·u_m),  t = u_k/|u_k|,
// normalised; uniform 1/n when the map is degenerate or the w̃ vanish (collinear spokes).
// Empty for an empty map. `used_fallback` (optional) tells whether the uniform weights were used.
std::vector<double> span_aware_weights(const DecalMap& map, bool* used_fallback = nullptr);

}  // namespace sk
