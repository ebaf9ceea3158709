// Selection brush costs on quad spheres: one dab (linear pass over the vertices) and the mirror
// map (sorted grid) against the all-pairs search it replaces. n = vertex count.
#include <benchmark/benchmark.h>


#include "bench/bench_meshes.h"
#include "core/mesh/selection_ops.h"

namespace {


void BM_Dab(benchmark::State& state) {
  const sk::Mesh& mesh = sk::bench::quad_sphere_with_vertices(static_cast<int>(state.range(0)));
  sk::VertexWeights weights = sk::VertexWeights::Zero(mesh.positions.rows());
  sk::BrushDab dab;
  dab.centre = Eigen::Vector3d(0.3, 0.4, 1).normalized();
  dab.radius = 0.1;  // a brush covering ~0.25% of the surface
  dab.strength = 1e-6;  // stays below saturation, so every dab changes the same vertices
  for (auto _ : state) benchmark::DoNotOptimize(sk::apply_dab(weights, *mesh.topology, mesh.positions, dab));
}

void BM_MirrorMap(benchmark::State& state) {
  const sk::Mesh& mesh = sk::bench::quad_sphere_with_vertices(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(sk::mirror_map(mesh.positions, 0, 1e-7));
}

// Naive baseline: nearest mirror image by testing every pair.
void BM_MirrorMapAllPairs(benchmark::State& state) {
  const sk::Mesh& mesh = sk::bench::quad_sphere_with_vertices(static_cast<int>(state.range(0)));
  const sk::Positions& x = mesh.positions;
  for (auto _ : state) {
    std::vector<int> map(x.rows(), -1);
    for (int v = 0; v < x.rows(); ++v) {
      Eigen::Vector3d p = x.row(v).transpose();
      p.x() = -p.x();
      double best = 1e-14;
      for (int u = 0; u < x.rows(); ++u) {
        const double d2 = (x.row(u).transpose() - p).squaredNorm();
        if (d2 <= best) best = d2, map[v] = u;
      }
    }
    benchmark::DoNotOptimize(map.data());
  }
}

}  // namespace

BENCHMARK(BM_Dab)->Name("Select/Dab")->Arg(10'000)->Arg(100'000)->Arg(400'000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MirrorMap)->Name("Select/MirrorMap")->Arg(10'000)->Arg(100'000)->Arg(400'000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MirrorMapAllPairs)->Name("Select/MirrorMapAllPairs")->Arg(10'000)
    ->Unit(benchmark::kMillisecond);
