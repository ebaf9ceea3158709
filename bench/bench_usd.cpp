// Opening a USD character against the same character as glTF: the ICT face after one linear
// subdivision (106,117 vertices) with 50 sculpts (its 11 expressions and mixes of two), written
// once as .glb and as .usdc (the `convert` path), then read with load_document:
//   Usd/OpenGltf/106117   the .glb (tinygltf, weld, quad recovery)
//   Usd/OpenUsd/106117    the .usdc (helper process: python3 start, pxr import, stage traversal,
//                         binary payload back)
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <stdexcept>

#include "bench/bench_meshes.h"
#include "core/io/io.h"
#include "tests/support/baselines/subdivide.h"

namespace sk {
namespace {

const char* const kExpressions[] = {"jawOpen",      "mouthSmile_L",  "mouthSmile_R", "eyeBlink_L",
                                    "eyeBlink_R",   "browInnerUp_L", "browDown_R",   "cheekPuff_L",
                                    "mouthFunnel",  "mouthPucker",   "noseSneer_L"};
constexpr int kVertices = 106117;

// The two files, written once per process into the temp folder.
const std::map<std::string, std::string>& character_files() {
  static const std::map<std::string, std::string> files = [] {
    const std::string dir = bench::shared_data_dir() + "/ict-facekit/";
    std::vector<std::string> sculpts;
    for (const char* name : kExpressions) sculpts.push_back(dir + name + ".obj");
    Document face = load_sculpt_set(dir + "generic_neutral_mesh.obj", sculpts);
    const Subdivision sub = subdivide_polygons(*face.topology);
    Document doc;
    doc.topology = sub.topology;
    doc.rest = subdivide_positions(sub, face.rest);
    std::vector<Positions> shapes;
    for (const Positions& s : sculpt_shapes(face)) shapes.push_back(subdivide_positions(sub, s));
    if (doc.num_vertices() != kVertices) throw std::runtime_error("unexpected ICT face size");
    for (int k = 0; k < 50; ++k) {
      const auto a = static_cast<size_t>(k % 11), b = static_cast<size_t>((7 * k + 3) % 11);
      Positions mix = k < 11 ? shapes[a] : Positions(shapes[a] + 0.5 * (shapes[b] - doc.rest));
      doc.add_sculpt("shape" + std::to_string(k), mix);
    }
    const std::string out = (std::filesystem::temp_directory_path() / "sculptkit-bench-usd").string();
    std::filesystem::create_directories(out);
    std::map<std::string, std::string> paths = {{"glb", out + "/face.glb"}, {"usd", out + "/face.usdc"}};
    save_document(doc, paths["glb"]);
    save_document(load_document(paths["glb"]), paths["usd"]);
    return paths;
  }();
  return files;
}

void open_file(benchmark::State& state, const std::string& kind) {
  const std::string path = character_files().at(kind);
  for (auto _ : state) {
    const Document doc = load_document(path);
    if (doc.num_vertices() != kVertices || doc.sculpts.size() != 50) state.SkipWithError("wrong document");
    benchmark::DoNotOptimize(doc.rest.data());
  }
}

void BM_OpenGltf(benchmark::State& state) { open_file(state, "glb"); }
void BM_OpenUsd(benchmark::State& state) { open_file(state, "usd"); }

BENCHMARK(BM_OpenGltf)->Name("Usd/OpenGltf/106117")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_OpenUsd)->Name("Usd/OpenUsd/106117")->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace sk
