// Small hand-built meshes and mesh helpers shared by several module tests.
#pragma once
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/selection.h"

namespace sk::test {

// A planar 4×3 patch (z = 0, counter-clockwise from +z) mixing polygon kinds: quad 0 split into
// a triangle pair, quads 6 and 7 merged into a hexagon, the other quads kept.
Mesh make_planar_mixed_patch();

// The faces of `t` as vertex lists, every index shifted by `offset` (to place a copy of `t` after
// `offset` other vertices in a combined mesh).
std::vector<std::vector<int>> faces_of(const Topology& t, int offset = 0);

// 1 for the vertices strictly within `radius` of `centre`, 0 elsewhere (a hard ball selection).
VertexWeights ball_selection(const Positions& x, const Eigen::Vector3d& centre, double radius);

// Deterministic uniform noise in [−amount, amount] added to every coordinate of the selected
// vertices (weight > 0), drawn from std::mt19937(seed) vertex by vertex, x, y, z.
Positions crumple(const Positions& x, const VertexWeights& selection, double amount, unsigned seed);
// The same noise on every vertex: non-planar quads, nothing accidentally symmetric.
Positions jitter(const Positions& x, double amount, unsigned seed);

// Largest per-vertex distance ‖a_v − b_v‖.
double max_distance(const Positions& a, const Positions& b);

}  // namespace sk::test
