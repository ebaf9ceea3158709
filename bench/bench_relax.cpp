// Relax benchmarks: a k-vertex geodesic disk relaxed for 20 sweeps inside a 200k-vertex quad
// sphere, against the naive whole-mesh Delta-Mush loop (as Blender's Corrective Smooth runs it)
// measured in the same binary. The counter ns_per_vertex_iteration = time / (k · 20).
#include <benchmark/benchmark.h>

#include <chrono>
#include <deque>
#include <random>

#include "delta_mush.h"
#include "primitives.h"
#include "relax.h"

namespace {

constexpr int kSweeps = 20;

struct Scene {
  sk::Mesh rest = sk::make_quad_sphere(183);
  sk::Positions noisy;
  sk::Relaxer relaxer{rest.topology, rest.positions};

  Scene() {
    std::mt19937 rng(1);
    std::normal_distribution<double> gauss(0.0, 0.002);
    noisy = rest.positions.unaryExpr([&](double x) { return x + gauss(rng); });
  }

  // Breadth-first disk of k vertices around vertex 0.
  sk::VertexWeights disk(int k) const {
    const sk::Topology& t = *rest.topology;
    sk::VertexWeights w = sk::VertexWeights::Zero(t.num_vertices());
    std::deque<int> queue{0};
    w[0] = 1;
    int count = 1;
    while (!queue.empty() && count < k) {
      const int v = queue.front();
      queue.pop_front();
      for (int j : t.ring(v))
        if (w[j] == 0 && count < k) w[j] = 1, ++count, queue.push_back(j);
    }
    return w;
  }
};

Scene& scene() {
  static Scene s;
  return s;
}

// Mean wall time per call divided by k · 20 (wall time: the 2-thread runs use both cores).
void report_ns_per_vertex_iteration(benchmark::State& state,
                                    std::chrono::steady_clock::time_point start, int k) {
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
  state.counters["ns_per_vertex_iteration"] =
      ns / (static_cast<double>(state.iterations()) * k * kSweeps);
}

void relax_region(benchmark::State& state, int threads, int rotation_interval) {
  Scene& s = scene();
  const int k = static_cast<int>(state.range(0));
  const sk::VertexWeights selection = s.disk(k);
  sk::RelaxOptions options;
  options.iterations = kSweeps;
  options.threads = threads;
  options.rotation_interval = rotation_interval;
  sk::Positions shape = s.noisy;
  sk::RelaxStats stats;
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    s.relaxer.relax_in_place(shape, selection, options, &stats);
    benchmark::DoNotOptimize(shape.data());
  }
  state.counters["moving"] = stats.moving_vertices;
  report_ns_per_vertex_iteration(state, start, k);
}

// Default options (rotations re-fitted every 4th sweep), and the fit in every sweep.
void BM_Relax(benchmark::State& state) { relax_region(state, 2, sk::RelaxOptions{}.rotation_interval); }
void BM_Relax1T(benchmark::State& state) { relax_region(state, 1, sk::RelaxOptions{}.rotation_interval); }
void BM_RelaxFitEverySweep(benchmark::State& state) { relax_region(state, 2, 1); }
void BM_RelaxFitEverySweep1T(benchmark::State& state) { relax_region(state, 1, 1); }

// Naive: whole-mesh, single-thread Delta-Mush evaluation with the region as its mask.
void BM_NaiveDeltaMushWholeMesh(benchmark::State& state) {
  Scene& s = scene();
  const int k = static_cast<int>(state.range(0));
  sk::DeltaMushOptions options;
  options.iterations = kSweeps;
  const sk::DeltaMush mush(s.rest.topology, s.rest.positions, s.disk(k), options);
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) benchmark::DoNotOptimize(mush.apply(s.noisy).data());
  report_ns_per_vertex_iteration(state, start, k);
}

void BM_RelaxImplicit(benchmark::State& state) {
  Scene& s = scene();
  const sk::VertexWeights selection = s.disk(static_cast<int>(state.range(0)));
  sk::RelaxOptions options;
  options.solver = sk::RelaxSolver::implicit_local_global;
  sk::RelaxStats stats;
  s.relaxer.relax(s.noisy, selection, options, &stats);  // factor once, outside the timing
  for (auto _ : state) benchmark::DoNotOptimize(s.relaxer.relax(s.noisy, selection, options).data());
}

void sizes(benchmark::internal::Benchmark* b) {
  for (int k : {10000, 50000, 200000}) b->Arg(k);
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

}  // namespace

BENCHMARK(BM_Relax)->Name("Relax/Iterations20")->Apply(sizes);
BENCHMARK(BM_Relax1T)->Name("Relax/Iterations20_1T")->Apply(sizes);
BENCHMARK(BM_RelaxFitEverySweep)->Name("Relax/Iterations20_FitEverySweep")->Apply(sizes);
BENCHMARK(BM_RelaxFitEverySweep1T)->Name("Relax/Iterations20_FitEverySweep_1T")->Apply(sizes);
BENCHMARK(BM_NaiveDeltaMushWholeMesh)->Name("Relax/NaiveDeltaMushWholeMesh20")->Apply(sizes);
BENCHMARK(BM_RelaxImplicit)->Name("Relax/ImplicitCachedFactor")->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();
