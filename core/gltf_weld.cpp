#include "gltf_weld.h"

#include <bit>
#include <cstdint>
#include <span>
#include <algorithm>
#include <map>
#include <unordered_map>

namespace sk {
namespace {

uint64_t bits(double v) { return std::bit_cast<uint64_t>(v == 0.0 ? 0.0 : v); }

struct KeyView {
  std::span<const double> values;
  bool operator==(const KeyView& other) const {
    for (size_t k = 0; k < values.size(); ++k)
      if (bits(values[k]) != bits(other.values[k])) return false;
    return true;
  }
};

struct KeyHash {
  size_t operator()(const KeyView& key) const {
    uint64_t h = 1469598103934665603ull;
    for (double v : key.values) h = (h ^ bits(v)) * 1099511628211ull;
    return static_cast<size_t>(h ^ (h >> 29));
  }
};

}  // namespace

WeldMap weld_equal_keys(const std::vector<double>& keys, int key_size, const std::vector<char>& use) {
  WeldMap map;
  const size_t count = use.size();
  map.welded.assign(count, -1);
  std::unordered_map<KeyView, int, KeyHash> first;
  first.reserve(count);
  for (size_t i = 0; i < count; ++i) {
    if (!use[i]) continue;
    KeyView key{std::span<const double>(keys.data() + i * key_size, static_cast<size_t>(key_size))};
    auto [it, inserted] = first.try_emplace(key, map.num_welded);
    if (inserted) ++map.num_welded;
    map.welded[i] = it->second;
  }
  return map;
}

int undo_nonmanifold_welds(WeldMap& map, const std::vector<std::array<int, 3>>& triangles) {
  std::vector<int> group_size(static_cast<size_t>(map.num_welded), 0);
  for (int w : map.welded)
    if (w >= 0) ++group_size[w];
  std::vector<char> undo(group_size.size(), 0);
  std::map<std::pair<int, int>, int> directed;  // welded edge → triangles using it that way
  for (const auto& t : triangles) {
    const int a = map.welded[t[0]], b = map.welded[t[1]], c = map.welded[t[2]];
    if (a == b || b == c || a == c) {
      undo[a] = undo[b] = undo[c] = 1;
      continue;
    }
    for (auto [u, v] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) ++directed[{u, v}];
  }
  for (const auto& [edge, count] : directed) {
    auto reverse = directed.find({edge.second, edge.first});
    const int total = count + (reverse == directed.end() ? 0 : reverse->second);
    if (count > 1 || total > 2) undo[edge.first] = undo[edge.second] = 1;
  }
  int undone = 0;
  for (size_t g = 0; g < undo.size(); ++g)
    if (undo[g] && group_size[g] > 1) ++undone;
  if (undone == 0) return 0;
  // Renumber: undone groups give each input vertex its own index.
  std::vector<int> renumber(group_size.size(), -1);
  int next = 0;
  for (int& w : map.welded) {
    if (w < 0) continue;
    if (undo[w] && group_size[w] > 1) {
      w = next++;
    } else {
      if (renumber[w] < 0) renumber[w] = next++;
      w = renumber[w];
    }
  }
  map.num_welded = next;
  return undone;
}

}  // namespace sk
