// Benchmark meshes shared by the bench_*.cpp modules, built once per process.
#pragma once
#include <string>
#include <vector>

#include "core/mesh/mesh.h"

namespace sk::bench {

// The quad sphere (sk::make_quad_sphere) whose vertex count 6n²+2 is closest to `vertices`.
const Mesh& quad_sphere_with_vertices(int vertices);

// Every vertex of seed's component in breadth-first order over 1-rings (ring order): its first
// k entries are the geodesic disk of k vertices the Bandage and Relax benchmarks paint.
std::vector<int> breadth_first_order(const Topology& topology, int seed);

// The shared data folder: $SK_SHARED_DATA_DIR when set (a worktree's data lives elsewhere), else
// the one next to the source tree.
std::string shared_data_dir();

// A line "Key:   N kB" of /proc/self/status, in MB (0 if absent).
double status_mb(const std::string& key);

// Resets the peak resident size to the current one (Linux ≥ 4.0), so that a later
// status_mb("VmHWM") is the peak of what runs in between.
void reset_peak_rss();

}  // namespace sk::bench
