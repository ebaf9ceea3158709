#include "core/mesh/parts.h"

#include <algorithm>

#include "core/base/error.h"

namespace sk {

bool part_carries(const Part& part, const std::string& name) {
  return std::find(part.sculpts.begin(), part.sculpts.end(), name) != part.sculpts.end();
}

PartMask parts_carrying(const std::vector<Part>& parts, const std::string& sculpt) {
  PartMask mask(parts.size());
  for (size_t p = 0; p < parts.size(); ++p) mask[p] = part_carries(parts[p], sculpt);
  return mask;
}

PartMask whole_meshes(const std::vector<Part>& parts, PartMask mask) {
  for (size_t p = 0; p < parts.size(); ++p)
    if (mask[p])
      for (size_t q = 0; q < parts.size(); ++q)
        if (parts[q].mesh == parts[p].mesh) mask[q] = true;
  return mask;
}

namespace {

std::string list_parts(const std::vector<Part>& parts) {
  std::string list;
  for (const Part& part : parts) list += (list.empty() ? "" : ", ") + part.node + " (mesh:" + part.mesh + ")";
  return list;
}

// Marks the parts `name` (a node name or mesh:NAME) refers to; false if none.
bool mark_named(const std::vector<Part>& parts, const std::string& name, PartMask& mask) {
  const std::string prefix = "mesh:";
  const bool is_mesh = name.rfind(prefix, 0) == 0;
  const std::string wanted = is_mesh ? name.substr(prefix.size()) : name;
  bool found = false;
  for (size_t p = 0; p < parts.size(); ++p)
    if ((is_mesh ? parts[p].mesh : parts[p].node) == wanted) mask[p] = found = true;
  return found;
}

}  // namespace

PartMask parse_parts_spec(const std::vector<Part>& parts, const std::string& spec, const std::string& where) {
  if (spec == "all") return PartMask(parts.size(), true);
  PartMask mask(parts.size());
  size_t begin = 0;
  while (begin <= spec.size()) {
    const size_t end = std::min(spec.find(',', begin), spec.size());
    const std::string name = spec.substr(begin, end - begin);
    if (!name.empty() && !mark_named(parts, name, mask))
      throw Error(where, "has no part '" + name + "'; its parts are " + list_parts(parts));
    begin = end + 1;
  }
  return whole_meshes(parts, mask);
}

std::vector<bool> vertex_mask(const std::vector<Part>& parts, const PartMask& mask, int num_vertices) {
  std::vector<bool> in(static_cast<size_t>(num_vertices));
  for (size_t p = 0; p < parts.size(); ++p)
    if (mask[p])
      std::fill_n(in.begin() + parts[p].first_vertex, parts[p].vertex_count, true);
  return in;
}

std::vector<int> vertex_parts(const std::vector<Part>& parts, int num_vertices) {
  std::vector<int> part(static_cast<size_t>(num_vertices), -1);
  for (size_t p = 0; p < parts.size(); ++p)
    std::fill_n(part.begin() + parts[p].first_vertex, parts[p].vertex_count, static_cast<int>(p));
  return part;
}

void keep_outside(const std::vector<Part>& parts, const PartMask& mask, const Positions& base, Positions& shape) {
  const std::vector<bool> in = vertex_mask(parts, mask, static_cast<int>(shape.rows()));
  for (Eigen::Index v = 0; v < shape.rows(); ++v)
    if (!in[static_cast<size_t>(v)]) shape.row(v) = base.row(v);
}

int IgnoredSelection::total() const {
  int n = 0;
  for (const auto& [part, count] : parts) n += count;
  return n;
}

std::string IgnoredSelection::describe(const std::vector<Part>& all) const {
  if (parts.empty()) return "";
  const int n = total();
  std::string text = "ignored " + std::to_string(n) + " selected " + (n == 1 ? "vertex" : "vertices") + " on";
  for (size_t i = 0; i < parts.size(); ++i)
    text += (i ? ", " : " ") + all[static_cast<size_t>(parts[i].first)].node + " (" +
            std::to_string(parts[i].second) + ")";
  return text;
}

IgnoredSelection restrict_selection(const std::vector<Part>& parts, const PartMask& mask, VertexWeights& weights) {
  IgnoredSelection ignored;
  for (size_t p = 0; p < parts.size(); ++p) {
    if (mask[p]) continue;
    auto block = weights.segment(parts[p].first_vertex, parts[p].vertex_count);
    const int count = static_cast<int>((block.array() > 0).count());
    if (count > 0) ignored.parts.emplace_back(static_cast<int>(p), count);
    block.setZero();
  }
  return ignored;
}

}  // namespace sk
