// Distance between two shapes with the same vertex order (a transfer result against a reference),
// optionally after removing the best translation or rigid motion of the first onto the second.
#pragma once
#include "core/mesh/mesh.h"

namespace sk {

enum class ShapeAlignment { none, translation, rigid };

// "none" / "translation" / "rigid"; throws sk::Error naming `where` otherwise.
ShapeAlignment parse_shape_alignment(const std::string& name, const std::string& where);

struct ShapeDistance {
  double rms = 0;            // sqrt(mean |a_i − b_i|²) after alignment
  double max = 0;            // max |a_i − b_i| after alignment
  int max_vertex = -1;       // where the max occurs
  double diagonal = 0;       // bounding-box diagonal of b (the reference)
  double rms_relative() const { return diagonal > 0 ? rms / diagonal : 0; }
  double max_relative() const { return diagonal > 0 ? max / diagonal : 0; }
};

// Inputs: shapes a and b (same rows), alignment of a onto b (least-squares translation, or
// Kabsch rotation + translation, never a reflection). Output: distances in b's units.
ShapeDistance measure_shape_distance(const Positions& a, const Positions& b,
                                     ShapeAlignment alignment);

}  // namespace sk
