// Parts of a document (its mesh nodes, the instances of its meshes) and which of them a tool may
// edit. Visibility is per part; tool scope and lock are per mesh, because an edit of a shared mesh
// reaches every instance of it.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "core/mesh/selection.h"

namespace sk {

// One mesh node of the scene and the document vertices it shows.
struct Part {
  std::string node;  // node name ("node N" for an unnamed node)
  std::string mesh;  // name of the mesh it shows; parts with the same mesh are its instances
  int first_vertex = 0, vertex_count = 0;
  std::vector<std::string> sculpts;  // the sculpts its mesh carries, in document order
};

// Per part: in scope (true) or not.
using PartMask = std::vector<bool>;

// Whether the part's mesh carries sculpt `name`.
bool part_carries(const Part& part, const std::string& name);

// Inputs: parts, a sculpt name. Output: the parts whose mesh carries it.
PartMask parts_carrying(const std::vector<Part>& parts, const std::string& sculpt);

// Widens a mask to whole meshes: a part is in it if any instance of its mesh is.
PartMask whole_meshes(const std::vector<Part>& parts, PartMask mask);

// Inputs: spec "all" or a comma-separated list of node names and `mesh:NAME` meshes. A bare
// name is always a node name, so a node and a mesh of the same name are told apart by `mesh:`.
// Output: the named parts widened to whole meshes. Throws sk::Error(where, …) for a name that
// matches nothing, listing the parts and their meshes.
PartMask parse_parts_spec(const std::vector<Part>& parts, const std::string& spec, const std::string& where);

// Per vertex: in a part of the mask (rows = `num_vertices`).
std::vector<bool> vertex_mask(const std::vector<Part>& parts, const PartMask& mask, int num_vertices);

// Per vertex: the index of the part showing it (rows = `num_vertices`; −1 for none).
std::vector<int> vertex_parts(const std::vector<Part>& parts, int num_vertices);

// Copies `base` onto `shape` on every vertex outside the mask's parts (both n×3).
void keep_outside(const std::vector<Part>& parts, const PartMask& mask, const Positions& base, Positions& shape);

// Selected vertices left out of a scope, per part that had some.
struct IgnoredSelection {
  std::vector<std::pair<int, int>> parts;  // (part, selected vertices ignored on it)
  int total() const;
  // "ignored 12 selected vertices on EyeL (7), EyeR (5)"; "" when nothing was ignored.
  std::string describe(const std::vector<Part>& parts) const;
};

// Zeroes the weights of the vertices outside the mask's parts; returns what it zeroed.
IgnoredSelection restrict_selection(const std::vector<Part>& parts, const PartMask& mask, VertexWeights& weights);

}  // namespace sk
