// Procedural quad meshes for tests and benchmarks.
#pragma once
#include "core/mesh/mesh.h"

namespace sk {

// Inputs: nx × ny quads, spacing. Output: planar grid in z = 0, (nx+1)(ny+1) vertices, vertex
// (i, j) at index j*(nx+1)+i, faces counter-clockwise seen from +z.
Mesh make_quad_grid(int nx, int ny, double spacing = 1.0);

// Inputs: n quads along each cube edge, radius. Output: closed quad sphere (cube projected onto the
// sphere), 6n² faces and 6n²+2 vertices, outward-facing. n = 183 gives ≈ 200k vertices.
Mesh make_quad_sphere(int n, double radius = 1.0);

}  // namespace sk
