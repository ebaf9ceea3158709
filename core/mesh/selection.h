// Vertex selections: per-vertex weights in [0, 1]; weight > 0 means selected (free, for solvers).
// Indices are the document's welded vertex order (for OBJ, the file's order).
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"

namespace sk {

using VertexWeights = Eigen::VectorXd;

// Inputs: spec "all", "sphere:x,y,z,r" (hard selection of vertices within r of the centre, in
// the coordinates of `positions`) or "file:PATH"; positions of the shape the sphere refers to.
// Throws sk::Error naming the spec or the file on malformed input.
VertexWeights parse_selection_spec(const std::string& spec, const Positions& positions);

// Inputs: text of a selection file: one 0-based vertex index per line, optional second column
// weight in [0, 1]; '#' starts a comment; blank lines ignored. `source` names it in errors.
VertexWeights parse_selection_text(const std::string& text, int num_vertices,
                                   const std::string& source);

// Writes weights in the same format (only vertices with weight > 0).
std::string format_selection_text(const VertexWeights& weights);

// Indices of the vertices with weight > 0, ascending.
std::vector<int> selected_vertices(const VertexWeights& weights);

}  // namespace sk
