// Benchmark meshes shared by the bench_*.cpp modules, built once per process.
#pragma once
#include <vector>

#include "core/mesh/mesh.h"

namespace sk::bench {

// The quad sphere (sk::make_quad_sphere) whose vertex count 6n²+2 is closest to `vertices`.
const Mesh& quad_sphere_with_vertices(int vertices);

// Every vertex of seed's component in breadth-first order over 1-rings (ring order): its first
// k entries are the geodesic disk of k vertices the Bandage and Relax benchmarks paint.
std::vector<int> breadth_first_order(const Topology& topology, int seed);

}  // namespace sk::bench
