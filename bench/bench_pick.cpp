// Brush picking: BVH ray cast vs testing every polygon, on quad spheres of 10k–400k vertices.
// Pick/Cast/<n> and Pick/BruteForce/<n> time one pick (n = vertex count); Pick/Build and
// Pick/Refit time what the app pays when the mesh is loaded and after each solve.
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <random>

#include "bench/bench_meshes.h"
#include "core/geometry/raycast.h"

namespace {


// Camera rays from 3 radii away towards random points near the sphere (most hit, some miss).
std::vector<std::array<Eigen::Vector3d, 2>> camera_rays(int count) {
  std::mt19937 rng(1);
  std::normal_distribution<double> g;
  std::vector<std::array<Eigen::Vector3d, 2>> rays;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d eye = 3 * Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const Eigen::Vector3d target = 1.1 * Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    rays.push_back({eye, target - eye});
  }
  return rays;
}

// Naive baseline: Möller–Trumbore on the fan triangles of every polygon.
double brute_force_distance(const sk::Topology& t, const sk::Positions& x, const Eigen::Vector3d& o,
                            const Eigen::Vector3d& d) {
  double best = std::numeric_limits<double>::infinity();
  for (int f = 0; f < t.num_faces(); ++f) {
    auto fv = t.face(f);
    const Eigen::Vector3d p0 = x.row(fv[0]).transpose();
    for (size_t k = 1; k + 1 < fv.size(); ++k) {
      const Eigen::Vector3d e1 = x.row(fv[k]).transpose() - p0;
      const Eigen::Vector3d e2 = x.row(fv[k + 1]).transpose() - p0;
      const Eigen::Vector3d p = d.cross(e2);
      const double det = e1.dot(p);
      if (det == 0) continue;
      const Eigen::Vector3d s = o - p0;
      const double u = s.dot(p) / det;
      if (u < 0 || u > 1) continue;
      const Eigen::Vector3d q = s.cross(e1);
      const double v = d.dot(q) / det;
      if (v < 0 || u + v > 1) continue;
      const double dist = e2.dot(q) / det;
      if (dist >= 0 && dist < best) best = dist;
    }
  }
  return best;
}

void BM_Cast(benchmark::State& state) {
  const sk::Mesh& mesh = sk::bench::quad_sphere_with_vertices(static_cast<int>(state.range(0)));
  const sk::RayCaster caster(mesh.topology, mesh.positions);
  const auto rays = camera_rays(1024);
  size_t i = 0;
  for (auto _ : state) {
    const auto& ray = rays[i++ % rays.size()];
    benchmark::DoNotOptimize(caster.cast(ray[0], ray[1]));
  }
  state.counters["vertices"] = static_cast<double>(mesh.positions.rows());
}

void BM_BruteForce(benchmark::State& state) {
  const sk::Mesh& mesh = sk::bench::quad_sphere_with_vertices(static_cast<int>(state.range(0)));
  const auto rays = camera_rays(1024);
  size_t i = 0;
  for (auto _ : state) {
    const auto& ray = rays[i++ % rays.size()];
    benchmark::DoNotOptimize(
        brute_force_distance(*mesh.topology, mesh.positions, ray[0], ray[1].normalized()));
  }
  state.counters["vertices"] = static_cast<double>(mesh.positions.rows());
}

void BM_Build(benchmark::State& state) {
  const sk::Mesh& mesh = sk::bench::quad_sphere_with_vertices(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    sk::RayCaster caster(mesh.topology, mesh.positions);
    benchmark::DoNotOptimize(caster.num_nodes());
  }
}

void BM_Refit(benchmark::State& state) {
  const sk::Mesh& mesh = sk::bench::quad_sphere_with_vertices(static_cast<int>(state.range(0)));
  sk::RayCaster caster(mesh.topology, mesh.positions);
  const sk::Positions moved = 1.01 * mesh.positions;
  for (auto _ : state) {
    caster.refit(moved);
    benchmark::ClobberMemory();
  }
}

}  // namespace

BENCHMARK(BM_Cast)->Name("Pick/Cast")->Arg(10'000)->Arg(100'000)->Arg(400'000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BruteForce)->Name("Pick/BruteForce")->Arg(10'000)->Arg(100'000)->Arg(400'000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Build)->Name("Pick/Build")->Arg(10'000)->Arg(100'000)->Arg(400'000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Refit)->Name("Pick/Refit")->Arg(10'000)->Arg(100'000)->Arg(400'000)
    ->Unit(benchmark::kMillisecond);
