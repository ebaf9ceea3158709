// Linear polygon subdivision: every n-gon becomes n quads through its edge midpoints and its
// centre (no smoothing). Used to build 100k–400k-vertex benchmark meshes from real characters
// while keeping every shape of a character consistent (X' = S X for each shape X).
#pragma once
#include <Eigen/SparseCore>

#include "core/mesh/mesh.h"

namespace sk {

struct Subdivision {
  TopologyPtr topology;  // V + E + F vertices: originals, then edge midpoints, then face centres
  // Row-stochastic map from old to new positions (new = weights · old).
  Eigen::SparseMatrix<double, Eigen::RowMajor> weights;
};

// Inputs: a polygon topology. Output: the subdivided topology and the position map. Face k of
// old face f (corner k first, counter-clockwise as in f) is new face face_start[f] + k.
Subdivision subdivide_polygons(const Topology& topology);

// Inputs: subdivision and positions of the old mesh. Output: positions of the new mesh.
Positions subdivide_positions(const Subdivision& subdivision, const Positions& positions);

}  // namespace sk
