// Welding of vertices that glTF split at UV seams and hard normals.
#pragma once
#include <array>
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

// Inputs: a weld map and triangles over the input vertices. Output: the map with every weld
// undone (its input vertices separate again) that makes the welded triangles non-manifold: an
// edge in more than two triangles or twice in one direction, or a triangle whose corners weld
// together. Coincident vertices of separate parts merge that way; seam copies do not.
// Welded vertices are renumbered in first-use order. Returns how many welds were undone.
int undo_nonmanifold_welds(WeldMap& map, const std::vector<std::array<int, 3>>& triangles);

}  // namespace sk
