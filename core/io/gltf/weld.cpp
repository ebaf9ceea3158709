#include "core/io/gltf/weld.h"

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

// The hash's high bits mixed into its low ones, which pick the slot (the keys are mostly floats
// widened to double, whose low mantissa bits are zero).
size_t spread(uint64_t h) {
  h = (h ^ (h >> 33)) * 0xff51afd7ed558ccdull;
  return static_cast<size_t>(h ^ (h >> 33));
}

// A welded vertex whose triangles form several fans (parts touching at one point) is
// non-manifold too. For merged vertices whose link (the far edges of their triangles) falls
// apart, returns per input vertex the fan its triangles belong to (−1 elsewhere).
std::vector<int> fan_of_input_vertex(const std::vector<int>& welded, const std::vector<int>& group_size,
                                     const std::vector<std::array<int, 3>>& triangles,
                                     const std::vector<char>& undo) {
  struct Corner {
    int input, a, b;  // input vertex at the corner, far edge of the triangle
  };
  std::unordered_map<int, std::vector<Corner>> corners;  // merged welded vertex → its corners
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const int w = welded[t[k]];
      if (group_size[w] > 1 && !undo[w])
        corners[w].push_back({t[k], welded[t[(k + 1) % 3]], welded[t[(k + 2) % 3]]});
    }
  std::vector<int> fan(welded.size(), -1);
  for (const auto& [vertex, list] : corners) {
    std::unordered_map<int, int> parent;
    auto find = [&](int x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    for (const Corner& c : list) {
      parent.try_emplace(c.a, c.a);
      parent.try_emplace(c.b, c.b);
      parent[find(c.a)] = find(c.b);
    }
    int roots = 0;
    for (const auto& entry : parent) roots += find(entry.first) == entry.first;
    if (roots < 2) continue;
    for (const Corner& c : list)
      if (fan[c.input] < 0) fan[c.input] = find(c.a);
  }
  return fan;
}

}  // namespace

WeldMap weld_equal_keys(const std::vector<double>& keys, int key_size, const std::vector<char>& use) {
  WeldMap map;
  const size_t count = use.size();
  map.welded.assign(count, -1);
  const auto key = [&](size_t i) {
    return KeyView{std::span<const double>(keys.data() + i * static_cast<size_t>(key_size), static_cast<size_t>(key_size))};
  };
  // Open addressing, probed linearly: a slot holds the first vertex of its key (−1: free), so the
  // table is one allocation, not one per vertex.
  const size_t slots = std::bit_ceil(2 * count + 1), mask = slots - 1;
  std::vector<int> first(slots, -1);
  for (size_t i = 0; i < count; ++i) {
    if (!use[i]) continue;
    const KeyView k = key(i);
    size_t s = spread(KeyHash{}(k)) & mask;
    while (first[s] >= 0 && !(key(static_cast<size_t>(first[s])) == k)) s = (s + 1) & mask;
    if (first[s] < 0) {
      first[s] = static_cast<int>(i);
      map.welded[i] = map.num_welded++;
    } else {
      map.welded[i] = map.welded[static_cast<size_t>(first[s])];
    }
  }
  return map;
}

void split_welds_by_rows(WeldMap& map, std::span<const float> rows) {
  const auto same_row = [&](size_t a, size_t b) {
    for (size_t c = 0; c < 3; ++c)
      if (bits(rows[3 * a + c]) != bits(rows[3 * b + c])) return false;
    return true;
  };
  // Per welded vertex: its first input vertex, and the vertex split off it for the next distinct
  // row (−1: none yet). Welds are mostly pairs at seams, so the chains are short.
  std::vector<int> first(static_cast<size_t>(map.num_welded), -1), split(first);
  for (size_t i = 0; i < map.welded.size(); ++i) {
    int w = map.welded[i];
    if (w < 0) continue;
    if (first[w] < 0) first[w] = static_cast<int>(i);
    while (!same_row(i, static_cast<size_t>(first[w]))) {
      if (split[w] < 0) {
        split[w] = map.num_welded++;
        first.push_back(static_cast<int>(i));
        split.push_back(-1);
      }
      w = split[w];
    }
    map.welded[i] = w;
  }
  std::vector<int> renumbered(first.size(), -1);
  int next = 0;
  for (int& w : map.welded)
    if (w >= 0) {
      if (renumbered[w] < 0) renumbered[w] = next++;
      w = renumbered[w];
    }
}

int undo_nonmanifold_welds(WeldMap& map, const std::vector<std::array<int, 3>>& triangles) {
  std::vector<int> group_size(static_cast<size_t>(map.num_welded), 0);
  for (int w : map.welded)
    if (w >= 0) ++group_size[w];
  // Groups on a non-manifold edge or a collapsed triangle are undone entirely.
  std::vector<char> undo(group_size.size(), 0);
  // An edge used twice in one direction (by two triangles, or with a third triangle on it): the
  // directed welded edges sorted, so equal ones are neighbours.
  std::vector<uint64_t> directed;
  directed.reserve(3 * triangles.size());
  for (const auto& t : triangles) {
    const int a = map.welded[t[0]], b = map.welded[t[1]], c = map.welded[t[2]];
    if (a == b || b == c || a == c) {
      undo[a] = undo[b] = undo[c] = 1;
      continue;
    }
    for (auto [u, v] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}})
      directed.push_back(static_cast<uint64_t>(u) << 32 | static_cast<uint32_t>(v));
  }
  std::sort(directed.begin(), directed.end());
  for (size_t k = 1; k < directed.size(); ++k)
    if (directed[k] == directed[k - 1]) undo[directed[k] >> 32] = undo[directed[k] & 0xffffffffu] = 1;
  // Groups whose triangles form several fans split into one vertex per fan.
  const std::vector<int> fan = fan_of_input_vertex(map.welded, group_size, triangles, undo);

  // New vertices in first-use order: one per old welded vertex, or one per (old vertex, part)
  // where a weld is undone or split into fans.
  std::vector<int> whole(group_size.size(), -1);
  std::map<std::pair<int, int>, int> parted;
  int next = 0;
  std::vector<char> split(group_size.size(), 0);
  for (size_t i = 0; i < map.welded.size(); ++i) {
    int& w = map.welded[i];
    if (w < 0) continue;
    int part = -1;
    if (group_size[w] > 1 && undo[w]) part = static_cast<int>(i);
    else if (fan[i] >= 0) part = fan[i];
    if (part < 0) {
      if (whole[w] < 0) whole[w] = next++;
      w = whole[w];
      continue;
    }
    split[w] = 1;
    const auto [it, added] = parted.try_emplace({w, part}, next);
    next += added;
    w = it->second;
  }
  map.num_welded = next;
  return static_cast<int>(std::count(split.begin(), split.end(), 1));
}

}  // namespace sk
