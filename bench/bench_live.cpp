// Live tool benchmarks on the ICT face at production size (26k, 106k after one linear
// subdivision, 422k after two), driving the app's headless layers the way the viewport does:
// DocumentSession (the selection the brush paints) → LiveTool (one solver per document, its
// rest-only setup started at document load) → LiveWorker → preview positions, plus the vertex
// normals the renderer uploads with them (a VertexNormalCache, as the renderer keeps them).
//
// The recorded stroke: 40 dabs on the chin of jawOpen with the app's default brush (40 px radius,
// spacing a quarter of it, smooth falloff, strength 0.6) in the app's framing of the face: four
// left-right passes of 10 dabs, each a little lower, so the selection grows with every dab. The first dab
// is painted with no tool active; then the key is pressed (first_ms: request → preview and
// normals) and the 39 remaining dabs run live, each waited for (p50_ms / p95_ms / max_ms).
// solve_only / update / refactor count how Bandage's factor followed the dabs; load_ms is the
// background setup at document load, waited for before the key press; cpu_p50_ms is the median
// dab's process CPU time and refactor_p50_ms the median factorization time of refactoring dabs.
//
// Naive baseline in the same run: a fresh solve from scratch per dab (sk::bandage, or a new
// Relaxer), plus the same normals, on an evenly spaced sample of the stroke's dabs (naive_first_ms
// is the first dab, naive_p50_ms / naive_max_ms over the sample); x_naive = naive_p50 / p50.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <map>
#include <stdexcept>
#include <string>

#include "app/ui/camera.h"
#include "bench/bench_meshes.h"
#include "app/ui/document_session.h"
#include "app/ui/live_tool.h"
#include "core/geometry/raycast.h"
#include "core/io/io.h"
#include "core/mesh/selection_ops.h"
#include "core/mesh/vertex_normal_cache.h"
#include "tests/support/baselines/subdivide.h"

namespace {

using Clock = std::chrono::steady_clock;
using sk::ui::ToolKind;

constexpr int kSizes[] = {26719, 106117, 422121};  // ICT face after 0, 1, 2 subdivisions
constexpr int kDabs = 40;
constexpr int kPassDabs = 10;  // dabs per left-right pass of the stroke
constexpr double kBrushRadiusPx = 40;  // the app's defaults
constexpr double kBrushStrength = 0.6;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

// The face document (rest + jawOpen) at a size, and the stroke's dabs on it.
struct Face {
  sk::Document document;
  std::vector<sk::BrushDab> dabs;
};

sk::Document face_document(int vertices) {
  const std::string dir = sk::bench::shared_data_dir() + "/ict-facekit/";
  sk::Document doc = sk::load_document(dir + "generic_neutral_mesh.obj");
  sk::Positions jaw = sk::load_document(dir + "jawOpen.obj").rest;
  for (int level = 0; level < 2 && doc.num_vertices() != vertices; ++level) {
    const sk::Subdivision sub = sk::subdivide_polygons(*doc.topology);
    doc.topology = sub.topology;
    doc.rest = sk::subdivide_positions(sub, doc.rest);
    jaw = sk::subdivide_positions(sub, jaw);
  }
  if (doc.num_vertices() != vertices) throw std::runtime_error("unexpected ICT face size");
  doc.obj.reset();
  doc.add_sculpt("jawOpen", jaw);
  return doc;
}

// The skin vertex jawOpen moves most (on the largest part, so not a tooth or the tongue).
int chin_vertex(const sk::Document& doc) {
  const sk::Topology& t = *doc.topology;
  std::vector<int> part_size(static_cast<size_t>(t.num_components()), 0);
  for (int c : t.component()) ++part_size[static_cast<size_t>(c)];
  const int skin = static_cast<int>(std::max_element(part_size.begin(), part_size.end()) -
                                    part_size.begin());
  int chin = -1;
  double largest = -1;
  const sk::Positions jaw = doc.sculpt_positions(0);
  for (int v = 0; v < t.num_vertices(); ++v) {
    const double moved = (jaw.row(v) - doc.rest.row(v)).norm();
    if (t.component()[static_cast<size_t>(v)] == skin && moved > largest) {
      largest = moved;
      chin = v;
    }
  }
  return chin;
}

// The app's framing (the rest bounding sphere, front view), the brush's screen-space radius and
// spacing turned into world units at the hit, aimed at the vertex jawOpen moves most (the chin).
std::vector<sk::BrushDab> chin_stroke(const sk::Document& doc) {
  const sk::Positions shape = doc.sculpt_positions(0);
  const Eigen::Vector3d lo = doc.rest.colwise().minCoeff(), hi = doc.rest.colwise().maxCoeff();
  sk::ui::OrbitCamera camera;
  camera.frame(0.5 * (lo + hi), std::max(0.5 * (hi - lo).norm(), 1e-3));
  const int chin = chin_vertex(doc);
  const Eigen::Vector3d centre = camera.project(shape.row(chin).transpose());
  const sk::RayCaster picker(doc.topology, shape);
  const double spacing = std::max(2.0, 0.25 * kBrushRadiusPx);
  std::vector<sk::BrushDab> dabs;
  for (int i = 0; i < kDabs; ++i) {
    // Passes of kPassDabs dabs, alternating direction, each 2 spacings below the last.
    const int pass = i / kPassDabs, along = i % kPassDabs;
    const double offset = spacing * (along - 0.5 * (kPassDabs - 1));
    const double x = centre.x() + (pass % 2 == 0 ? offset : -offset);
    const double y = centre.y() + 0.25 * kBrushRadiusPx + 2 * spacing * pass;
    const sk::ui::Ray ray = camera.ray_through(x, y);
    const auto hit = picker.cast(ray.origin, ray.direction);
    if (!hit)
      throw std::runtime_error("dab " + std::to_string(i) + " of the recorded stroke (" +
                               std::to_string(x) + ", " + std::to_string(y) + ") left the face");
    sk::BrushDab dab;
    dab.centre = hit->point;
    dab.radius = kBrushRadiusPx * camera.world_per_pixel(camera.project(hit->point).z());
    dab.strength = kBrushStrength;
    dabs.push_back(dab);
  }
  return dabs;
}

const Face& face(int vertices) {
  static std::map<int, Face> cache;
  auto it = cache.find(vertices);
  if (it == cache.end()) {
    Face f{face_document(vertices), {}};
    f.dabs = chin_stroke(f.document);
    it = cache.emplace(vertices, std::move(f)).first;
  }
  return it->second;
}

// Dab k of the stroke on the session's selection (measured on the sculpt being painted).
void paint(sk::ui::DocumentSession& session, const Face& f, int k) {
  sk::apply_dab(session.selection_for_stroke(), *f.document.topology, session.active_positions(),
                f.dabs[static_cast<size_t>(k)]);
}

// Process CPU time (all threads): robust when other jobs share the cores.
double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

struct StrokeTimes {
  double load_ms = 0, first_ms = 0;
  std::vector<double> dab_ms, dab_cpu_ms, refactor_ms;
  int counts[4] = {0, 0, 0, 0};  // per sk::DirichletUpdate
  int last_vertices = 0;
};

// The live path: paint dab 0, press the key, paint the rest; every result is waited for.
StrokeTimes live_stroke(const Face& f, ToolKind kind) {
  StrokeTimes t;
  sk::ui::DocumentSession session(f.document);
  sk::ui::LiveTool tool;
  const auto load = Clock::now();
  tool.set_document(f.document.topology, f.document.rest);
  tool.wait_precomputed();
  t.load_ms = ms_since(load);
  const sk::ui::ToolSettings settings;
  sk::VertexNormalCache normals;  // as the renderer keeps them
  normals.update(*f.document.topology, session.active_positions());
  session.begin_stroke();
  paint(session, f, 0);
  for (int k = 0; k < kDabs; ++k) {
    const auto start = Clock::now();
    const double cpu_start = cpu_ms();
    if (k > 0) paint(session, f, k);
    tool.request(kind, session.active_positions(), session.selection(), settings);
    tool.wait();
    if (!tool.poll()) throw std::runtime_error("live solve failed: " + tool.last_error());
    benchmark::DoNotOptimize(normals.update(*f.document.topology, *tool.preview()));
    const double ms = ms_since(start);
    const sk::ui::LiveStatus status = tool.status();
    if (k == 0) {
      t.first_ms = ms;
    } else {
      t.dab_ms.push_back(ms);
      t.dab_cpu_ms.push_back(cpu_ms() - cpu_start);
      if (status.update == sk::DirichletUpdate::refactor) t.refactor_ms.push_back(status.factor_ms);
    }
    ++t.counts[static_cast<int>(status.update)];
    t.last_vertices = status.vertices;
  }
  session.end_stroke();
  return t;
}

// The naive path on `samples` evenly spaced dabs of the same stroke: a fresh solve per dab.
std::vector<double> naive_stroke(const Face& f, ToolKind kind, int samples) {
  sk::ui::DocumentSession session(f.document);
  const sk::Document& d = f.document;
  std::vector<double> ms;
  int next_sample = 0;
  for (int k = 0; k < kDabs; ++k) {
    paint(session, f, k);
    if (k < next_sample * (kDabs - 1) / std::max(samples - 1, 1)) continue;
    ++next_sample;
    const auto start = Clock::now();
    const sk::Positions out =
        kind == ToolKind::bandage
            ? sk::bandage(d.topology, d.rest, session.active_positions(), session.selection(),
                          sk::BandageOptions{})
            : sk::Relaxer(d.topology, d.rest)
                  .relax(session.active_positions(), session.selection(), sk::RelaxOptions{});
    benchmark::DoNotOptimize(sk::vertex_normals(*d.topology, out));
    ms.push_back(ms_since(start));
  }
  return ms;
}

int naive_samples(ToolKind kind, int vertices) {
  if (kind == ToolKind::relax) return vertices > 200000 ? 4 : 8;
  return vertices > 200000 ? 2 : vertices > 50000 ? 4 : 8;
}

void BM_Stroke(benchmark::State& state, ToolKind kind, int vertices) {
  const Face& f = face(vertices);
  for (auto _ : state) {
    const StrokeTimes t = live_stroke(f, kind);
    const std::vector<double> naive = naive_stroke(f, kind, naive_samples(kind, vertices));
    double total = t.first_ms;
    for (double ms : t.dab_ms) total += ms;
    state.SetIterationTime(1e-3 * total);
    state.counters["load_ms"] = t.load_ms;
    state.counters["first_ms"] = t.first_ms;
    state.counters["p50_ms"] = percentile(t.dab_ms, 0.5);
    state.counters["p95_ms"] = percentile(t.dab_ms, 0.95);
    state.counters["max_ms"] = *std::max_element(t.dab_ms.begin(), t.dab_ms.end());
    state.counters["cpu_p50_ms"] = percentile(t.dab_cpu_ms, 0.5);
    if (kind == ToolKind::bandage) {
      state.counters["solve_only"] = t.counts[static_cast<int>(sk::DirichletUpdate::solve_only)];
      state.counters["update"] = t.counts[static_cast<int>(sk::DirichletUpdate::update)];
      state.counters["refactor"] = t.counts[static_cast<int>(sk::DirichletUpdate::refactor)];
      if (!t.refactor_ms.empty()) state.counters["refactor_p50_ms"] = percentile(t.refactor_ms, 0.5);
    }
    state.counters["last_vertices"] = t.last_vertices;
    state.counters["naive_first_ms"] = naive.front();
    state.counters["naive_p50_ms"] = percentile(naive, 0.5);
    state.counters["naive_max_ms"] = *std::max_element(naive.begin(), naive.end());
    state.counters["x_naive"] = percentile(naive, 0.5) / percentile(t.dab_ms, 0.5);
  }
}

void register_all() {
  for (int n : kSizes)
    for (auto [kind, name] : {std::pair{ToolKind::bandage, "Live/BandageStroke/"},
                              std::pair{ToolKind::relax, "Live/RelaxStroke/"}})
      benchmark::RegisterBenchmark((name + std::to_string(n)).c_str(), BM_Stroke, kind, n)
          ->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);
}

const bool registered = (register_all(), true);

}  // namespace
