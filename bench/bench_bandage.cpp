// Bandage benchmarks: per-dab latency in a 200k-vertex quad sphere (make_quad_sphere(183))
// with a BFS-grown free disk of k vertices growing by 64 per dab, for
//   naive     — libigl-style: extract A_FF and −A_FC X_C, Eigen SimplicialLDLT analyze + factor,
//               solve the 3 columns (refactor on every dab);
//   sculptkit — BandageSolver (cached region factor, CHOLMOD rowadd/rowdel, refactor when needed),
// plus Bandage/SolveOnly/<k> (same free set, new positions), which also measures its memory floor
// (streaming the factor's stored entries, value + row index, twice, as one back-substitution
// must), and Bandage/KeepVolume/<k> (solve-only with keep volume on). Every dab is timed on its own
// (manual time); counters p50_ms / p95_ms are per-dab medians and 95th percentiles, refactors is
// how many dabs of the run refactored, and update / solve / other split the median dab into the
// factor change, the back-substitution and the O(n) rest (selection scan, result copy).
#include <benchmark/benchmark.h>

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <chrono>
#include <ctime>
#include <memory>

#include "core/tools/bandage/bandage.h"
#include "bench/bench_meshes.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Scene {
  const sk::Mesh& sphere = sk::bench::quad_sphere_with_vertices(200936);  // make_quad_sphere(183)
  sk::Positions current;        // the "sculpt" to bandage: a wavy version of the sphere
  std::vector<int> bfs_order = sk::bench::breadth_first_order(*sphere.topology, 0);
  Eigen::SparseMatrix<double> A;  // k = 2 polygon energy matrix (for the naive baseline)
  std::unique_ptr<sk::BandageSolver> solver;
};

Scene& scene() {
  static Scene* s = [] {
    auto* sc = new Scene;
    const sk::Topology& t = *sc->sphere.topology;
    sc->current = sc->sphere.positions;
    for (int v = 0; v < sc->current.rows(); ++v)
      sc->current.row(v) *= 1.0 + 0.05 * std::sin(40 * sc->current(v, 0)) *
                                       std::cos(30 * sc->current(v, 1));
    sc->A = sk::bandage_energy_matrix(
        sk::build_laplacian(t, sc->sphere.positions, sk::LaplacianKind::polygon), 2);
    sc->solver = std::make_unique<sk::BandageSolver>(sc->sphere.topology, sc->sphere.positions);
    return sc;
  }();
  return *s;
}

sk::VertexWeights disk(const Scene& s, int k) {
  sk::VertexWeights w = sk::VertexWeights::Zero(s.current.rows());
  for (int i = 0; i < k; ++i) w(s.bfs_order[static_cast<size_t>(i)]) = 1.0;
  return w;
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Process CPU time (all threads, BLAS included): robust when other jobs share the 2 cores.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Per-dab wall and CPU times of one run.
struct DabTimes {
  std::vector<double> wall_ms, cpu_ms;
  Clock::time_point wall_start;
  double cpu_start = 0;
  void start() {
    wall_start = Clock::now();
    cpu_start = cpu_seconds();
  }
  void stop(benchmark::State& state) {
    const double wall = seconds_since(wall_start);
    cpu_ms.push_back(1e3 * (cpu_seconds() - cpu_start));
    wall_ms.push_back(1e3 * wall);
    state.SetIterationTime(wall);
  }
};

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

void report(benchmark::State& state, const DabTimes& times, int refactors) {
  state.counters["p50_ms"] = percentile(times.wall_ms, 0.5);
  state.counters["p95_ms"] = percentile(times.wall_ms, 0.95);
  state.counters["cpu_p50_ms"] = percentile(times.cpu_ms, 0.5);
  state.counters["cpu_p95_ms"] = percentile(times.cpu_ms, 0.95);
  state.counters["refactors"] = refactors;
}

// libigl min_quad_with_fixed-style: slice, factor from scratch, solve each column.
sk::Positions naive_solve(const Scene& s, const std::vector<int>& free) {
  const int n = static_cast<int>(s.A.rows());
  std::vector<int> local(static_cast<size_t>(n), -1);
  for (size_t i = 0; i < free.size(); ++i) local[static_cast<size_t>(free[i])] = static_cast<int>(i);
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(free.size()), 3);
  for (size_t j = 0; j < free.size(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(s.A, free[j]); it; ++it) {
      const int l = local[static_cast<size_t>(it.row())];
      if (l >= 0)
        triplets.emplace_back(l, static_cast<int>(j), it.value());
      else
        rhs.row(static_cast<Eigen::Index>(j)) -= it.value() * s.current.row(it.row());
    }
  Eigen::SparseMatrix<double> Aff(static_cast<Eigen::Index>(free.size()),
                                  static_cast<Eigen::Index>(free.size()));
  Aff.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(Aff);
  const Eigen::MatrixXd x = ldlt.solve(rhs);
  sk::Positions out = s.current;
  for (size_t j = 0; j < free.size(); ++j) out.row(free[j]) = x.row(static_cast<Eigen::Index>(j));
  return out;
}

void BM_DabNaive(benchmark::State& state, int k) {
  Scene& s = scene();
  std::vector<int> free(s.bfs_order.begin(), s.bfs_order.begin() + k);
  DabTimes times;
  for (auto _ : state) {
    free.insert(free.end(), s.bfs_order.begin() + static_cast<long>(free.size()),
                s.bfs_order.begin() + static_cast<long>(free.size()) + 64);
    std::vector<int> sorted = free;
    std::sort(sorted.begin(), sorted.end());
    times.start();
    benchmark::DoNotOptimize(naive_solve(s, sorted));
    times.stop(state);
  }
  report(state, times, static_cast<int>(times.wall_ms.size()));
}

void BM_DabSculptkit(benchmark::State& state, int k) {
  Scene& s = scene();
  sk::VertexWeights selection = disk(s, k);
  s.solver->solve(s.current, selection);  // the stroke so far (a jump: refactor, untimed)
  int grown = k, refactors = 0;
  DabTimes times;
  std::vector<double> factor_ms, solve_ms, other_ms;
  sk::Positions out;
  for (auto _ : state) {
    for (int i = grown; i < grown + 64; ++i) selection(s.bfs_order[static_cast<size_t>(i)]) = 1.0;
    grown += 64;
    sk::BandageStats stats;
    times.start();
    s.solver->solve(s.current, selection, out, &stats);
    times.stop(state);
    refactors += stats.update == sk::DirichletUpdate::refactor;
    factor_ms.push_back(stats.factor_ms);
    solve_ms.push_back(stats.solve_ms);
    other_ms.push_back(stats.total_ms - stats.factor_ms - stats.solve_ms);
  }
  report(state, times, refactors);
  state.counters["update_p50_ms"] = percentile(factor_ms, 0.5);  // factor change (rowadd/refactor)
  state.counters["solve_p50_ms"] = percentile(solve_ms, 0.5);    // RHS + back-substitution
  state.counters["other_p50_ms"] = percentile(other_ms, 0.5);
}

// Median time of two passes over `entries` doubles and row indices, with independent accumulators
// so the loop is bound by memory, not by the latency of one floating-point add chain.
double stream_floor_ms(long entries) {
  const std::vector<double> values(static_cast<size_t>(entries), 1.0);
  const std::vector<int> rows(static_cast<size_t>(entries), 1);
  std::vector<double> times;
  for (int run = 0; run < 11; ++run) {
    const auto start = Clock::now();
    for (int pass = 0; pass < 2; ++pass) {
      double sum[4] = {0, 0, 0, 0};
      size_t e = 0;
      for (; e + 4 <= values.size(); e += 4)
        for (size_t lane = 0; lane < 4; ++lane) sum[lane] += values[e + lane] * rows[e + lane];
      for (; e < values.size(); ++e) sum[0] += values[e] * rows[e];
      benchmark::DoNotOptimize(sum);
    }
    times.push_back(1e3 * seconds_since(start));
  }
  return percentile(times, 0.5);
}

void BM_SolveOnly(benchmark::State& state, int k) {
  Scene& s = scene();
  const sk::VertexWeights selection = disk(s, k);
  s.solver->solve(s.current, selection);
  const sk::Positions other = s.current * 1.01;  // scrubbing to another sculpt
  DabTimes times;
  sk::Positions out;
  int refactors = 0;
  bool flip = false;
  long factor_entries = 0;
  for (auto _ : state) {
    sk::BandageStats stats;
    times.start();
    s.solver->solve(flip ? other : s.current, selection, out, &stats);
    times.stop(state);
    refactors += stats.update != sk::DirichletUpdate::solve_only;
    factor_entries = stats.factor_entries;
    flip = !flip;
  }
  report(state, times, refactors);
  const double floor_ms = stream_floor_ms(factor_entries);
  state.counters["factor_M"] = 1e-6 * static_cast<double>(factor_entries);
  state.counters["floor_ms"] = floor_ms;
  state.counters["x_floor"] = percentile(times.wall_ms, 0.5) / floor_ms;
}

// Keep volume on the solve-only path: the same free set each call, so the time is the plain
// back-substitution plus the volume fit (one more back-substitution per outer step).
void BM_KeepVolume(benchmark::State& state, int k) {
  Scene& s = scene();
  const sk::VertexWeights selection = disk(s, k);
  s.solver->set_keep_volume(true);
  s.solver->solve(s.current, selection);
  DabTimes times;
  sk::Positions out;
  int steps = 0;
  for (auto _ : state) {
    sk::BandageStats stats;
    times.start();
    s.solver->solve(s.current, selection, out, &stats);
    times.stop(state);
    steps = stats.volume_steps;
  }
  s.solver->set_keep_volume(false);
  report(state, times, 0);
  state.counters["volume_steps"] = steps;
}

// Dabs per run: enough for stable medians, few enough that the disk stays near k and the naive
// 100k case (seconds per dab) finishes.
int naive_dabs(int k) { return k >= 100000 ? 2 : k >= 20000 ? 4 : k >= 10000 ? 8 : 16; }
int sculptkit_dabs(int k) { return k >= 5000 ? 40 : 12; }

void register_all() {
  for (int k : {1000, 5000, 10000, 20000, 100000}) {
    benchmark::RegisterBenchmark(("Bandage/Dab/naive/" + std::to_string(k)).c_str(), BM_DabNaive, k)
        ->Iterations(naive_dabs(k))->UseManualTime()->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("Bandage/Dab/sculptkit/" + std::to_string(k)).c_str(),
                                 BM_DabSculptkit, k)
        ->Iterations(sculptkit_dabs(k))->UseManualTime()->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("Bandage/SolveOnly/" + std::to_string(k)).c_str(), BM_SolveOnly, k)
        ->Iterations(30)->UseManualTime()->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("Bandage/KeepVolume/" + std::to_string(k)).c_str(),
                                 BM_KeepVolume, k)
        ->Iterations(10)->UseManualTime()->Unit(benchmark::kMillisecond);
  }
}

const bool registered = (register_all(), true);

}  // namespace
