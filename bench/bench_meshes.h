// Benchmark meshes shared by the bench_*.cpp modules, built once per process.
#pragma once
#include "mesh.h"

namespace sk::bench {

// The quad sphere (sk::make_quad_sphere) whose vertex count 6n²+2 is closest to `vertices`.
const Mesh& quad_sphere_with_vertices(int vertices);

}  // namespace sk::bench
