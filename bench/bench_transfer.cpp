// Sculpt Transfer benchmarks on the ICT face (26.7k vertices) and its linear subdivisions (≈106k,
// ≈420k): factor once per target, then 100 sculpts, against a naive Eigen SimplicialLDLT
// implementation solving one column at a time.
//
//   Transfer/Factor/<n>           precompute_transfer_target (K assembly, AMD analysis, CHOLMOD)
//   Transfer/FactorNaive/<n>      Eigen SimplicialLDLT analyse + factor of the same matrix
//   Transfer/Sculpts100/<n>       100 sculpts after factorization, shared factor only
//                                 (hold_static_vertices = false): assembly + blocked solve
//   Transfer/Sculpts100Held/<n>   the default rule (static vertices held exactly: one local
//                                 factorization per distinct moved set)
//   Transfer/Sculpts100Naive/<n>  per-face dense fits + SimplicialLDLT, one column at a time
//   Transfer/Library/<n>          a real shape library (the 11 ICT expressions + 89 mixes) onto
//                                 the 4 ICT identities, factor included, as the CLI batch runs it
// The Sculpts100 family reports peak_rss_mb, the process's peak resident memory so far (all
// inputs of every size run before included), transfer_peak_mb, the peak the transfer call adds
// to what is resident before it (its output included), factor_mb, the factor's entries, and
// output_mb, the output in doubles.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <Eigen/SparseCholesky>
#include <fstream>
#include <map>
#include <random>
#include <stdexcept>
#include <sys/resource.h>

#include "bench/bench_meshes.h"
#include "core/io/io.h"
#include "tests/support/baselines/subdivide.h"
#include "core/tools/transfer/transfer.h"

namespace sk {
namespace {

// The CPU model (from /proc/cpuinfo) in the benchmark's context header.
const bool kCpuModelInContext = [] {
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);)
    if (line.rfind("model name", 0) == 0) {
      benchmark::AddCustomContext("cpu_model", line.substr(line.find(':') + 2));
      break;
    }
  return true;
}();

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // Linux reports KiB
}

using bench::reset_peak_rss;
using bench::status_mb;

struct Case {
  TopologyPtr topology;
  Positions source_rest, target_rest;
  std::vector<Positions> sculpts;  // 100 expression mixes on the neutral
  std::vector<const Positions*> pointers;
};

// Benchmark argument: vertex count of the ICT face after 0, 1 or 2 linear subdivisions.
constexpr int kSizes[] = {26719, 106117, 422121};

const Case& ict_case(int vertices) {
  int levels = 0;
  while (levels < 2 && kSizes[levels] != vertices) ++levels;
  static std::map<int, Case> cases;
  auto it = cases.find(levels);
  if (it != cases.end()) return it->second;
  const std::string dir = bench::shared_data_dir() + "/ict-facekit/";
  const Document neutral = load_document(dir + "generic_neutral_mesh.obj");
  std::vector<Positions> expressions;
  for (const char* name : {"jawOpen", "mouthSmile_L", "mouthSmile_R", "eyeBlink_L", "eyeBlink_R",
                           "browInnerUp_L", "browDown_R", "cheekPuff_L", "mouthFunnel",
                           "mouthPucker", "noseSneer_L"})
    expressions.push_back(load_document(dir + name + ".obj").rest - neutral.rest);
  Positions identity = neutral.rest;
  const double weights[] = {0.8, -0.6, 0.5, 0.7};
  for (int i = 0; i < 4; ++i)
    identity += weights[i] * (load_document(dir + "identity00" + std::to_string(i) + ".obj").rest - neutral.rest);
  identity = identity * Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix().transpose();

  Case c;
  c.topology = neutral.topology;
  c.source_rest = neutral.rest;
  c.target_rest = identity;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(expressions.size()) - 1);
  std::uniform_real_distribution<double> weight(0.2, 1.0);
  for (int s = 0; s < 100; ++s) {
    Positions sculpt = neutral.rest;
    for (int k = 0; k < 3; ++k) sculpt += weight(rng) * expressions[pick(rng)];
    c.sculpts.push_back(sculpt);
  }
  for (int l = 0; l < levels; ++l) {
    const Subdivision sub = subdivide_polygons(*c.topology);
    c.topology = sub.topology;
    c.source_rest = subdivide_positions(sub, c.source_rest);
    c.target_rest = subdivide_positions(sub, c.target_rest);
    for (auto& s : c.sculpts) s = subdivide_positions(sub, s);
  }
  if (c.topology->num_vertices() != vertices) throw std::runtime_error("unexpected ICT size");
  Case& stored = cases[levels] = std::move(c);
  for (auto& s : stored.sculpts) stored.pointers.push_back(&s);
  return stored;
}

void BM_Factor(benchmark::State& state) {
  const Case& c = ict_case(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    TransferTarget t = precompute_transfer_target(c.topology, c.target_rest);
    benchmark::DoNotOptimize(t.num_components());
  }
  state.counters["vertices"] = c.topology->num_vertices();
}

// The shared system with one vertex per component pinned (what the factor holds).
Eigen::SparseMatrix<double> pinned_full_matrix(const TransferTarget& t) {
  std::vector<char> pinned(t.laplacian().rows(), 0);
  for (int v : t.pinned_vertices()) pinned[v] = 1;
  Eigen::SparseMatrix<double> K = t.laplacian().selfadjointView<Eigen::Lower>();
  for (int col = 0; col < K.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, col); it; ++it)
      if (pinned[it.row()] || pinned[col]) it.valueRef() = it.row() == col ? 1.0 : 0.0;
  return K;
}

void BM_FactorNaive(benchmark::State& state) {
  const Case& c = ict_case(static_cast<int>(state.range(0)));
  const TransferTarget t = precompute_transfer_target(c.topology, c.target_rest);
  const Eigen::SparseMatrix<double> K = pinned_full_matrix(t);
  for (auto _ : state) {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(K);
    benchmark::DoNotOptimize(ldlt.info());
  }
}

void run_sculpts(benchmark::State& state, bool hold) {
  const Case& c = ict_case(static_cast<int>(state.range(0)));
  const TransferTarget t = precompute_transfer_target(c.topology, c.target_rest);
  TransferOptions options;
  options.hold_static_vertices = hold;
  const double resident_before = status_mb("VmRSS");
  reset_peak_rss();
  for (auto _ : state) {
    TransferResult r = transfer_sculpts(t, c.source_rest, c.pointers, options);
    benchmark::DoNotOptimize(r.sculpts.data());
  }
  state.counters["vertices"] = c.topology->num_vertices();
  state.counters["peak_rss_mb"] = peak_rss_mb();
  // What the transfer adds on top of the resident inputs and factor (output included).
  state.counters["transfer_peak_mb"] = status_mb("VmHWM") - resident_before;
  state.counters["factor_mb"] = t.factor_entries() * (sizeof(double) + sizeof(int)) / double(1 << 20);
  state.counters["output_mb"] = 100.0 * c.topology->num_vertices() * 3 * sizeof(double) / (1 << 20);
}

void BM_Sculpts100(benchmark::State& state) { run_sculpts(state, false); }
void BM_Sculpts100Held(benchmark::State& state) { run_sculpts(state, true); }

// Naive: per face, dense least-squares fit and SVD with dynamic matrices, serial; the shared
// system solved by Eigen one right-hand-side column at a time; translation as in the library's
// shared-factor mode (mean static displacement zero per component).
void BM_Sculpts100Naive(benchmark::State& state) {
  const Case& c = ict_case(static_cast<int>(state.range(0)));
  const TransferTarget t = precompute_transfer_target(c.topology, c.target_rest);
  const Topology& topo = *c.topology;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(pinned_full_matrix(t));
  const int nv = topo.num_vertices();
  auto augmented = [&](const Positions& p, int f) {
    const int n = topo.face_size(f);
    Eigen::Matrix3Xd a(3, n + 1);
    a.leftCols(n) = face_edge_vectors(topo, p, f);
    const Eigen::Vector3d area = face_vector_area(topo, p, f);
    a.col(n) = area / std::sqrt(area.norm());
    return a;
  };
  for (auto _ : state) {
    for (const Positions* sculpt : c.pointers) {
      Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nv, 3);
      for (int f = 0; f < topo.num_faces(); ++f) {
        const Eigen::Matrix3Xd src = augmented(c.source_rest, f), pose = augmented(*sculpt, f),
                               tgt = augmented(c.target_rest, f);
        const Eigen::Matrix3d Fbar =
            src.transpose().colPivHouseholderQr().solve(pose.transpose()).transpose();
        Eigen::JacobiSVD<Eigen::Matrix3d> svd(tgt * src.transpose(), Eigen::ComputeFullU | Eigen::ComputeFullV);
        Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
        D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
        const Eigen::Matrix3d R = svd.matrixU() * D * svd.matrixV().transpose();
        const int n = topo.face_size(f);
        const Eigen::Matrix3Xd g = R * Fbar * R.transpose() * tgt.leftCols(n) - tgt.leftCols(n);
        auto fv = topo.face(f);
        for (int k = 0; k < n; ++k) {
          rhs.row(fv[(k + 1) % n]) += g.col(k).transpose();
          rhs.row(fv[k]) -= g.col(k).transpose();
        }
      }
      for (int v : t.pinned_vertices()) rhs.row(v).setZero();
      Eigen::MatrixXd u(nv, 3);
      for (int col = 0; col < 3; ++col) u.col(col) = ldlt.solve(rhs.col(col));
      benchmark::DoNotOptimize(u.data());
    }
  }
  state.counters["vertices"] = nv;
}

// The library: the 11 expressions and 89 seeded mixes of 2–4 of them, as full positions.
struct Library {
  TopologyPtr topology;
  Positions neutral;
  std::vector<Positions> identities, shapes;
  std::vector<const Positions*> pointers;
};

const Library& ict_library() {
  static const Library library = [] {
    const std::string dir = bench::shared_data_dir() + "/ict-facekit/";
    const Document neutral = load_document(dir + "generic_neutral_mesh.obj");
    Library l{neutral.topology, neutral.rest, {}, {}, {}};
    for (int i = 0; i < 4; ++i)
      l.identities.push_back(load_document(dir + "identity00" + std::to_string(i) + ".obj").rest);
    for (const char* name : {"jawOpen", "mouthSmile_L", "mouthSmile_R", "eyeBlink_L", "eyeBlink_R",
                             "browInnerUp_L", "browDown_R", "cheekPuff_L", "mouthFunnel",
                             "mouthPucker", "noseSneer_L"})
      l.shapes.push_back(load_document(dir + name + ".obj").rest);
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> pick(0, 10), terms(2, 4);
    std::uniform_real_distribution<double> weight(0.2, 1.0);
    for (int s = 0; s < 89; ++s) {
      Positions mix = l.neutral;
      for (int k = terms(rng); k > 0; --k) mix += weight(rng) * (l.shapes[pick(rng)] - l.neutral);
      l.shapes.push_back(mix);
    }
    for (const auto& s : l.shapes) l.pointers.push_back(&s);
    return l;
  }();
  return library;
}

void BM_Library(benchmark::State& state) {
  const Library& l = ict_library();
  for (auto _ : state)
    for (const Positions& identity : l.identities) {
      const TransferTarget t = precompute_transfer_target(l.topology, identity);
      TransferResult r = transfer_sculpts(t, l.neutral, l.pointers);
      benchmark::DoNotOptimize(r.sculpts.data());
    }
  state.counters["shapes"] = static_cast<double>(l.shapes.size() * l.identities.size());
  state.counters["vertices"] = l.topology->num_vertices();
}

BENCHMARK(BM_Factor)->Name("Transfer/Factor")->Arg(kSizes[0])->Arg(kSizes[1])->Arg(kSizes[2])->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FactorNaive)->Name("Transfer/FactorNaive")->Arg(kSizes[0])->Arg(kSizes[1])->Arg(kSizes[2])->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Sculpts100)->Name("Transfer/Sculpts100")->Arg(kSizes[0])->Arg(kSizes[1])->Arg(kSizes[2])->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Sculpts100Held)->Name("Transfer/Sculpts100Held")->Arg(kSizes[0])->Arg(kSizes[1])->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Library)->Name("Transfer/Library")->Arg(kSizes[0])->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Sculpts100Naive)->Name("Transfer/Sculpts100Naive")->Arg(kSizes[0])->Arg(kSizes[1])->Arg(kSizes[2])->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace sk
