// Welding of vertices that glTF split at UV seams and hard normals.
#pragma once
#include <array>
#include <span>
#include <vector>

namespace sk {

struct WeldMap {
  std::vector<int> welded;  // per input vertex: its welded vertex (numbered in first-use order)
  int num_welded = 0;
};

// Inputs: one key of `key_size` doubles per vertex (row-major), e.g. the position followed by
// every morph target's delta. Output: vertices with bit-identical keys (−0 equals +0) share one
// welded index; vertices with `use[i] == false` map to −1 and are not counted.
WeldMap weld_equal_keys(const std::vector<double>& keys, int key_size, const std::vector<char>& use);

// Inputs: a weld map and one more block of 3 columns per input vertex (`rows`, row-major, in the
// map's order, e.g. one morph target's deltas). Output: the map of the keys extended by those
// columns: welded vertices whose rows differ (bits compared as doubles, −0 equals +0) are split
// apart, renumbered in first-use order. So a mesh welds on its positions, then on each target in
// turn, with no key table holding every target at once.
void split_welds_by_rows(WeldMap& map, std::span<const float> rows);

// Inputs: a weld map and triangles over the input vertices. Output: the map with every weld
// undone (its input vertices separate again) that makes the welded triangles non-manifold: an
// edge in more than two triangles or twice in one direction, or a triangle whose corners weld
// together. Coincident vertices of separate parts merge that way; seam copies do not.
// Welded vertices are renumbered in first-use order. Returns how many welds were undone.
int undo_nonmanifold_welds(WeldMap& map, const std::vector<std::array<int, 3>>& triangles);

}  // namespace sk
