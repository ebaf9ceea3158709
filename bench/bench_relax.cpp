// Relax benchmarks: a k-vertex geodesic disk relaxed for 20 sweeps inside a 200k-vertex quad
// sphere, against the naive whole-mesh Delta-Mush loop (as Blender's Corrective Smooth runs it)
// measured in the same binary, and against a plain float CSR Laplacian kernel over the same region
// (the floor a fused sweep is compared with). The counter ns_per_vertex_iteration is CPU time of
// the benchmark thread / (k · 20) for single-thread runs (robust on a loaded machine) and wall
// time / (k · 20) for the 2-thread runs.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <ctime>
#include <random>

#include "bench/bench_meshes.h"
#include "tests/support/baselines/delta_mush.h"
#include "core/tools/relax/relax.h"

namespace {

constexpr int kSweeps = 20;

struct Scene {
  const sk::Mesh& rest = sk::bench::quad_sphere_with_vertices(200936);  // make_quad_sphere(183)
  const std::vector<int> bfs_order = sk::bench::breadth_first_order(*rest.topology, 0);
  sk::Positions noisy;
  sk::Relaxer relaxer{rest.topology, rest.positions};

  Scene() {
    std::mt19937 rng(1);
    std::normal_distribution<double> gauss(0.0, 0.002);
    noisy = rest.positions.unaryExpr([&](double x) { return x + gauss(rng); });
  }

  // Breadth-first disk of k vertices around vertex 0.
  sk::VertexWeights disk(int k) const {
    sk::VertexWeights w = sk::VertexWeights::Zero(rest.topology->num_vertices());
    for (int i = 0; i < k; ++i) w[bfs_order[static_cast<size_t>(i)]] = 1;
    return w;
  }
};

Scene& scene() {
  static Scene s;
  return s;
}

double thread_cpu_ns() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e9 * static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec);
}

// Time per call divided by k · 20: thread CPU time for one thread, wall time for more.
class VertexIterationTimer {
 public:
  explicit VertexIterationTimer(int threads) : threads_(threads) {}
  void report(benchmark::State& state, int k) const {
    const double ns =
        threads_ == 1
            ? thread_cpu_ns() - cpu_start_
            : std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start_)
                  .count();
    state.counters["ns_per_vertex_iteration"] =
        ns / (static_cast<double>(state.iterations()) * k * kSweeps);
  }

 private:
  int threads_;
  double cpu_start_ = thread_cpu_ns();
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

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
  s.relaxer.relax_in_place(shape, selection, options, &stats);  // region built outside the timing
  shape = s.noisy;
  const VertexIterationTimer timer(threads);
  for (auto _ : state) {
    s.relaxer.relax_in_place(shape, selection, options, &stats);
    benchmark::DoNotOptimize(shape.data());
  }
  state.counters["moving"] = stats.moving_vertices;
  state.counters["newton_steps_per_vertex"] =
      static_cast<double>(stats.rotation_steps) / std::max(stats.moving_vertices, 1);
  timer.report(state, k);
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
  const VertexIterationTimer timer(1);
  for (auto _ : state) benchmark::DoNotOptimize(mush.apply(s.noisy).data());
  timer.report(state, k);
}

// Naive floor: float CSR uniform-Laplacian Jacobi sweeps over the k region vertices (rows for the
// region, columns into the whole mesh), no rest data, no rotations, one thread.
void BM_NaiveFloatCsrRegion(benchmark::State& state) {
  Scene& s = scene();
  const sk::Topology& t = *s.rest.topology;
  const int k = static_cast<int>(state.range(0));
  const sk::VertexWeights selection = s.disk(k);
  std::vector<int> rows, row_start{0}, col;
  std::vector<float> weight;
  for (int v = 0; v < t.num_vertices(); ++v) {
    if (!(selection[v] > 0)) continue;
    rows.push_back(v);
    const auto ring = t.ring(v);
    for (int j : ring) col.push_back(j), weight.push_back(1.0f / static_cast<float>(ring.size()));
    row_start.push_back(static_cast<int>(col.size()));
  }
  const std::vector<float> start(s.noisy.data(), s.noisy.data() + s.noisy.size());  // n×3 rows
  std::array<std::vector<float>, 2> x{start, start};
  const VertexIterationTimer timer(1);
  for (auto _ : state) {
    for (int sweep = 0; sweep < kSweeps; ++sweep) {
      const float* in = x[sweep & 1].data();
      float* out = x[(sweep + 1) & 1].data();
      for (size_t r = 0; r < rows.size(); ++r) {
        const float* xi = in + 3 * rows[r];
        float d[3] = {0, 0, 0};
        for (int e = row_start[r]; e < row_start[r + 1]; ++e)
          for (int c = 0; c < 3; ++c) d[c] += weight[e] * (in[3 * col[e] + c] - xi[c]);
        for (int c = 0; c < 3; ++c) out[3 * rows[r] + c] = xi[c] + 0.5f * d[c];
      }
    }
    benchmark::DoNotOptimize(x[0].data());
  }
  timer.report(state, k);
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
BENCHMARK(BM_NaiveFloatCsrRegion)->Name("Relax/NaiveFloatCsrRegion20")->Apply(sizes);
BENCHMARK(BM_NaiveDeltaMushWholeMesh)->Name("Relax/NaiveDeltaMushWholeMesh20")->Apply(sizes);
BENCHMARK(BM_RelaxImplicit)->Name("Relax/ImplicitCachedFactor")->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();
