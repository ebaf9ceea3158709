// Opening a big rig: the ICT face after 1 or 2 linear subdivisions (106,117 or 422,121 vertices)
// with S shapes, each moving a contiguous 5–30 % of the head (a breadth-first disk around a seed,
// a smooth bump), written once per process as a .glb with dense float morph targets, then read
// with load_document, timed alone (not the memory trims around it nor the document's release):
//   Document/Open/<vertices>/<shapes>
// and one 106k shape OBJ of a sculpt set read for its positions (Document/ReadShapeObj) against
// the full OBJ reader and connectivity check (Document/ReadShapeObjFullReader, the baseline).
// Counters: file_mb, the .glb's size; open_peak_mb, the peak resident memory the open adds to what
// was resident before it (the document it returns included); document_mb, what the opened
// document still holds resident afterwards. Freed memory is handed back to the system
// (malloc_trim) before each reading, so that neither counts what the C library merely kept.
#include <benchmark/benchmark.h>
#include <algorithm>
#include <chrono>

#include <filesystem>
#include <malloc.h>
#include <map>
#include <stdexcept>
#include <utility>

#include "app/ui/document_session.h"
#include "bench/bench_meshes.h"
#include "core/io/io.h"
#include "core/io/obj.h"
#include "core/io/recovery.h"
#include "core/tools/bandage/bandage.h"
#include "tests/support/baselines/subdivide.h"

namespace sk {
namespace {

// The ICT neutral, linearly subdivided `levels` times.
Document subdivided_neutral(int levels) {
  Document doc = load_document(bench::shared_data_dir() + "/ict-facekit/generic_neutral_mesh.obj");
  for (int l = 0; l < levels; ++l) {
    const Subdivision sub = subdivide_polygons(*doc.topology);
    doc.topology = sub.topology;
    doc.rest = subdivide_positions(sub, doc.rest);
  }
  doc.obj.reset();
  return doc;
}

// Shape k: the first 5–30 % of the head's vertices in breadth-first order from a seed on it,
// moved along one direction by a bump that falls off linearly with that order.
Positions shape_moving_a_region(const Document& doc, const std::vector<int>& head, int k) {
  const int seed = head[static_cast<size_t>(k) * 7919 % head.size()];
  const std::vector<int> order = bench::breadth_first_order(*doc.topology, seed);
  const double fraction = 0.05 + 0.25 * ((k * 37) % 100) / 100.0;
  const auto moved = std::min(order.size(), static_cast<size_t>(fraction * static_cast<double>(head.size())));
  const Eigen::RowVector3d direction = Eigen::RowVector3d(std::sin(k), std::cos(k), 0.5).normalized();
  Positions p = doc.rest;
  for (size_t r = 0; r < moved; ++r)
    p.row(order[r]) += 0.3 * (1.0 - static_cast<double>(r) / static_cast<double>(moved)) * direction;
  return p;
}

// The file for (vertices, shapes), written on first use into the temp folder.
const std::string& rig_file(int vertices, int shapes) {
  static std::map<std::pair<int, int>, std::string> files;
  auto it = files.find({vertices, shapes});
  if (it != files.end()) return it->second;
  Document doc = subdivided_neutral(vertices > 106117 ? 2 : 1);
  if (doc.num_vertices() != vertices) throw std::runtime_error("unexpected ICT face size");
  const std::vector<int> head = bench::breadth_first_order(*doc.topology, 0);
  if (head.size() * 4 < static_cast<size_t>(vertices)) throw std::runtime_error("vertex 0 is not on the head");
  for (int k = 0; k < shapes; ++k) doc.add_sculpt("shape" + std::to_string(k), shape_moving_a_region(doc, head, k));
  const auto folder = std::filesystem::temp_directory_path() / "sculptkit-bench-document";
  std::filesystem::create_directories(folder);
  const std::string path = (folder / ("face_" + std::to_string(vertices) + "_" + std::to_string(shapes) + ".glb")).string();
  save_document(doc, path);
  return files[{vertices, shapes}] = path;
}

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

void BM_Open(benchmark::State& state) {
  const auto vertices = static_cast<int>(state.range(0)), shapes = static_cast<int>(state.range(1));
  const std::string& path = rig_file(vertices, shapes);
  double open_peak = 0, held = 0;
  for (auto _ : state) {
    malloc_trim(0);
    const double before = bench::status_mb("VmRSS");
    bench::reset_peak_rss();
    const auto start = std::chrono::steady_clock::now();
    const Document doc = load_document(path);
    state.SetIterationTime(elapsed_ms(start) / 1000.0);  // the open alone, not the trims and the document's release
    open_peak = bench::status_mb("VmHWM") - before;
    malloc_trim(0);
    held = bench::status_mb("VmRSS") - before;
    if (doc.num_vertices() != vertices || static_cast<int>(doc.sculpts.size()) != shapes)
      state.SkipWithError("wrong document");
    benchmark::DoNotOptimize(doc.rest.data());
  }
  state.counters["file_mb"] = static_cast<double>(std::filesystem::file_size(path)) / (1024.0 * 1024.0);
  state.counters["open_peak_mb"] = open_peak;
  state.counters["document_mb"] = held;
}

// The app's autosave (the recovery file: every sculpt's moved rows) against a full save of the
// same opened rig (glTF write-back to a new file), both timed here; x_full_save is their ratio.
void BM_Autosave(benchmark::State& state) {
  const auto vertices = static_cast<int>(state.range(0)), shapes = static_cast<int>(state.range(1));
  const Document doc = load_document(rig_file(vertices, shapes));
  const auto folder = std::filesystem::temp_directory_path() / "sculptkit-bench-document";
  const std::string saved = (folder / "saved.glb").string(), recovery = (folder / "autosave.skrecovery").string();
  const auto save_start = std::chrono::steady_clock::now();
  save_document(doc, saved);
  const double save_ms = elapsed_ms(save_start);
  std::filesystem::remove(saved);
  double autosave_ms = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    write_recovery(recovery, doc, VertexWeights(), 0);
    state.SetIterationTime(1e-3 * elapsed_ms(start));
    autosave_ms += elapsed_ms(start);
  }
  autosave_ms /= static_cast<double>(state.iterations());
  state.counters["full_save_ms"] = save_ms;
  state.counters["x_full_save"] = autosave_ms / save_ms;
  state.counters["recovery_mb"] = static_cast<double>(std::filesystem::file_size(recovery)) / (1024.0 * 1024.0);
  std::filesystem::remove(recovery);
}

BENCHMARK(BM_Autosave)
    ->Name("Document/Autosave")
    ->Args({106117, 300})
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime();

// The `size` vertices of `part` (ascending) nearest to `seed` at rest: what a sphere brush paints.
VertexWeights region_around(const Positions& rest, const std::vector<int>& part, int seed, int size) {
  std::vector<std::pair<double, int>> distance;
  for (int v : part) distance.emplace_back((rest.row(v) - rest.row(seed)).squaredNorm(), v);
  std::nth_element(distance.begin(), distance.begin() + size, distance.end());
  VertexWeights weights = VertexWeights::Zero(rest.rows());
  for (int k = 0; k < size; ++k) weights[distance[static_cast<size_t>(k)].second] = 1;
  return weights;
}

// The app's undo after 100 Bandage applies of ~5k-vertex regions, each on another sculpt of the
// 300-shape rig: undo_mb is what the session holds over the opened state (freed heap handed
// back first); then every step is undone and the sculpts compared with the opened ones.
void BM_UndoMemory(benchmark::State& state) {
  const auto vertices = static_cast<int>(state.range(0)), shapes = static_cast<int>(state.range(1));
  for (auto _ : state) {
    ui::DocumentSession session(load_document(rig_file(vertices, shapes)));
    const Document opened = session.document();
    BandageSolver bandage(opened.topology, opened.rest);
    std::vector<int> head;  // vertex 0's connected part, the head
    for (int v = 0; v < vertices; ++v)
      if (opened.topology->component()[static_cast<size_t>(v)] == opened.topology->component()[0]) head.push_back(v);
    std::vector<VertexWeights> regions;
    for (size_t k = 0; k < 5; ++k) regions.push_back(region_around(opened.rest, head, head[k * head.size() / 5], 5000));
    malloc_trim(0);
    const double before = bench::status_mb("VmRSS");
    for (int apply = 0; apply < 100; ++apply) {
      const int sculpt = apply * 3;
      session.set_active_sculpt(sculpt);
      const Positions result = bandage.solve(session.active_positions(), regions[apply % regions.size()]);
      if (!session.set_sculpt_positions(sculpt, result, "Bandage").empty()) state.SkipWithError("apply failed");
    }
    session.set_active_sculpt(-1);  // the session's dense copy of the active sculpt is not undo
    malloc_trim(0);
    state.counters["undo_mb"] = bench::status_mb("VmRSS") - before;
    int undone = 0;
    for (; session.history().can_undo(); ++undone) session.undo();
    bool restored = undone == 100;
    for (int k = 0; k < shapes && restored; ++k)
      restored = session.document().sculpts[k].shape.moved_rows() == opened.sculpts[k].shape.moved_rows() &&
                 session.document().sculpts[k].shape.moved_positions() == opened.sculpts[k].shape.moved_positions();
    if (!restored) state.SkipWithError("not every apply was undone back to the opened rig");
    state.counters["undone"] = undone;
  }
}

BENCHMARK(BM_UndoMemory)
    ->Name("Document/UndoMemory")
    ->Args({106117, 300})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

BENCHMARK(BM_Open)
    ->Name("Document/Open")
    ->Args({106117, 3})
    ->Args({106117, 44})
    ->Args({106117, 300})
    ->Args({422121, 3})
    ->Args({422121, 44})
    ->Args({422121, 300})
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime();

// A sculpt library's shape file: the 106k face's OBJ rest and one shape of it, written once.
struct ShapeFiles {
  std::string rest, shape;
  Document rest_document;
};

const ShapeFiles& shape_files() {
  static const ShapeFiles files = [] {
    Document doc = subdivided_neutral(1);
    const std::vector<int> head = bench::breadth_first_order(*doc.topology, 0);
    const auto folder = std::filesystem::temp_directory_path() / "sculptkit-bench-document";
    std::filesystem::create_directories(folder);
    ShapeFiles f{(folder / "neutral_106117.obj").string(), (folder / "shape_106117.obj").string(), {}};
    save_document(doc, f.rest);
    write_obj_shape(doc, shape_moving_a_region(doc, head, 3), f.shape);
    f.rest_document = load_document(f.rest);
    return f;
  }();
  return files;
}

// One shape of a sculpt set as load_sculpt_set reads it (read_obj_shape) and, as the baseline, the
// full reader plus the connectivity check it used before.
void BM_ReadShape(benchmark::State& state) {
  const ShapeFiles& f = shape_files();
  for (auto _ : state) {
    const Positions x = read_obj_shape(f.shape, f.rest_document.topology, f.rest);
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["file_mb"] = static_cast<double>(std::filesystem::file_size(f.shape)) / (1024.0 * 1024.0);
}

void BM_ReadShapeFullReader(benchmark::State& state) {
  const ShapeFiles& f = shape_files();
  for (auto _ : state) {
    const Document shape = read_obj(f.shape, f.rest_document.topology);
    check_same_connectivity(*shape.topology, f.shape, *f.rest_document.topology, f.rest);
    benchmark::DoNotOptimize(shape.rest.data());
  }
}

BENCHMARK(BM_ReadShape)->Name("Document/ReadShapeObj/106117")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ReadShapeFullReader)->Name("Document/ReadShapeObjFullReader/106117")->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace sk
