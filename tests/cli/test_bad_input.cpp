// Hostile and broken input through the CLI and the document loader (cases that need no CLI run
// are in tests/io/test_io.cpp).
//
// Every rejected file must give: exit code 1, exactly one stderr line
// "sculptkit-cli: error: <file>: <problem>", no crash, an existing output file left byte for byte
// as it was and no new (partial or temporary) file in the output folder. The glTF/GLB and OBJ
// corpus is generated here from a small valid quad-with-morph-target file
// (tests/support/quad_gltf.h), so it is reproducible;
// Debian's assimp-testmodels files are read from /usr/share/assimp/models; files that have to be
// fixed bytes (fuzzer reproducers) live in tests/data/bad/.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/base/atomic_file.h"
#include "core/base/error.h"
#include "core/io/io.h"
#include "tests/support/quad_gltf.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using test::append;
using test::folder_listing;
using test::glb_bytes;
using test::Gltf;
using test::gltf_text;
using test::quad_gltf;
using test::quoted;
using test::write_file;

const std::string kAssimp = "/usr/share/assimp/models";

// ---------------------------------------------------------------------------------------------
// Assertions

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// Exit 1 and one stderr line naming the file; `fragment` (lower case, may be empty) must appear.
void expect_error_line(const test::CommandResult& r, const std::string& arguments,
                       const std::string& file, const std::string& fragment) {
  EXPECT_EQ(r.exit_code, 1) << arguments << "\nstderr: " << r.err;
  const std::string prefix = "sculptkit-cli: error: " + file + ": ";
  EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << "message does not start with '" << prefix
                                        << "': " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "not one line: " << r.err;
  EXPECT_FALSE(r.err.empty() || r.err.back() != '\n') << r.err;
  if (!fragment.empty()) {
    EXPECT_NE(lower(r.err).find(fragment), std::string::npos)
        << "message does not mention '" << fragment << "': " << r.err;
  }
}

void expect_cli_error(const std::string& arguments, const std::string& file,
                      const std::string& fragment) {
  expect_error_line(test::run_cli(arguments), arguments, file, fragment);
}

// load_document throws sk::Error whose message starts with the path.
void expect_load_error(const std::string& path, const std::string& fragment) {
  try {
    const Document doc = load_document(path);
    ADD_FAILURE() << path << " loaded (" << doc.num_vertices() << " vertices)";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << e.what();
    if (!fragment.empty()) {
      EXPECT_NE(lower(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }
}

// The valid quad written as a .gltf (the partner of a bad file in `transfer`).
std::string good_gltf(const std::string& dir) {
  return write_file(dir + "/good.gltf", gltf_text(quad_gltf()));
}

const char* const kOldOutput = "old output: must survive a failed run\n";

// `transfer` with the bad file as source (and, separately, as target): exit 1, the existing
// output keeps its bytes, a new output path is not created, no temporary file is left behind.
void expect_outputs_untouched(const std::string& bad, const std::string& fragment) {
  const std::string dir = test::make_temp_dir("bad-outputs");
  const std::string good = good_gltf(dir);
  const std::string existing = write_file(dir + "/existing.gltf", kOldOutput);
  const auto before = folder_listing(dir);
  expect_cli_error("transfer --source " + quoted(bad) + " --target " + quoted(good) + " -o " +
                       quoted(existing),
                   bad, fragment);
  expect_cli_error("transfer --source " + quoted(good) + " --target " + quoted(bad) + " -o " +
                       quoted(dir + "/new.gltf"),
                   bad, fragment);
  EXPECT_EQ(read_file_bytes(existing), kOldOutput);
  EXPECT_EQ(folder_listing(dir), before) << "a file appeared next to the outputs";
}

struct BadCase {
  std::string name;
  std::string extension;  // ".gltf" or ".glb"
  std::string fragment;   // lower-case word the message must contain ("" = any)
  std::function<void(Gltf&)> corrupt;
};

void set_accessor(Gltf& g, int accessor, const std::string& key, const json& value) {
  g.doc["accessors"][accessor][key] = value;
}

std::vector<BadCase> generated_gltf_cases() {
  std::vector<BadCase> cases;
  auto both = [&](const std::string& name, const std::string& fragment,
                  std::function<void(Gltf&)> corrupt) {
    cases.push_back({name, ".gltf", fragment, corrupt});
    cases.push_back({name, ".glb", fragment, corrupt});
  };
  both("position_accessor_past_view_end", "", [](Gltf& g) { set_accessor(g, 1, "count", 5); });
  both("position_offset_past_view_end", "",
       [](Gltf& g) { set_accessor(g, 1, "byteOffset", 40); });
  both("index_accessor_past_view_end", "", [](Gltf& g) { set_accessor(g, 0, "count", 600); });
  both("view_past_buffer_end", "", [](Gltf& g) { g.doc["bufferViews"][2]["byteLength"] = 480; });
  both("stride_smaller_than_element", "stride",
       [](Gltf& g) { g.doc["bufferViews"][1]["byteStride"] = 8; });
  both("morph_target_count_differs", "", [](Gltf& g) { set_accessor(g, 2, "count", 3); });
  both("position_not_vec3", "", [](Gltf& g) { set_accessor(g, 1, "type", "VEC2"); });
  both("index_out_of_range", "", [](Gltf& g) {
    const uint16_t nine = 9;
    std::memcpy(g.bin.data() + 4, &nine, 2);
  });
  both("nan_position", "finite", [](Gltf& g) {
    const float nan = std::nanf("");
    std::memcpy(g.bin.data() + 16 + 4, &nan, 4);
  });
  both("infinite_target_delta", "finite", [](Gltf& g) {
    const float inf = INFINITY;
    std::memcpy(g.bin.data() + 64 + 8, &inf, 4);
  });
  both("sparse_index_out_of_range", "", [](Gltf& g) {
    append<uint16_t>(g.bin, {1, 100});
    append<float>(g.bin, {0, 0, 1, 0, 0, 2});
    g.doc["buffers"][0]["byteLength"] = g.bin.size();
    g.doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 112}, {"byteLength", 4}});
    g.doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 116}, {"byteLength", 24}});
    g.doc["accessors"][2]["sparse"] = {{"count", 2},
                                       {"indices", {{"bufferView", 3}, {"componentType", 5123}}},
                                       {"values", {{"bufferView", 4}}}};
  });
  for (int mode : {0, 1, 2, 3})
    both("mode_" + std::to_string(mode) + "_points_or_lines", "triangle",
         [mode](Gltf& g) { g.doc["meshes"][0]["primitives"][0]["mode"] = mode; });
  both("missing_position", "", [](Gltf& g) {
    g.doc["meshes"][0]["primitives"][0]["attributes"] = {{"NORMAL", 1}};
  });
  both("accessor_index_out_of_range", "",
       [](Gltf& g) { g.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 99; });
  both("node_mesh_out_of_range", "", [](Gltf& g) { g.doc["nodes"][0]["mesh"] = 7; });
  both("node_cycle", "", [](Gltf& g) {
    g.doc["nodes"][0]["children"] = {1};
    g.doc["nodes"].push_back({{"children", {0}}});
  });
  // Declared sizes that would need far more memory than the machine has: refused up front.
  both("absurd_buffer_length", "", [](Gltf& g) { g.doc["buffers"][0]["byteLength"] = 1e15; });
  both("absurd_accessor_count", "",
       [](Gltf& g) { set_accessor(g, 1, "count", 4000000000u); });
  both("absurd_view_length", "",
       [](Gltf& g) { g.doc["bufferViews"][1]["byteLength"] = 1ull << 40; });
  both("absurd_sparse_count", "", [](Gltf& g) {
    g.doc["accessors"][2]["sparse"] = {{"count", 3000000000u},
                                       {"indices", {{"bufferView", 0}, {"componentType", 5123}}},
                                       {"values", {{"bufferView", 1}}}};
  });
  cases.push_back({"not_json", ".gltf", "", [](Gltf& g) { g.doc = "{ this is not json"; }});
  cases.push_back({"no_meshes", ".gltf", "mesh", [](Gltf& g) {
                     g.doc.erase("meshes");
                     g.doc["nodes"] = json::array({json::object()});
                   }});
  return cases;
}

std::string write_case(const std::string& dir, const BadCase& c) {
  Gltf g = quad_gltf();
  c.corrupt(g);
  const std::string path = dir + "/" + c.name + c.extension;
  if (c.name == "not_json") return write_file(path, "{ this is not json");
  return write_file(path, c.extension == ".glb" ? glb_bytes(g) : gltf_text(g));
}

// `info FILE` with the address space limited to 4 GB, so a loader that trusts a declared size and
// allocates for it fails instead of succeeding on a large machine. Sanitizer builds reserve huge
// shadow regions, so there the limit is left off (the fuzzers' -malloc_limit_mb covers it).
#if defined(__SANITIZE_ADDRESS__)
#define SK_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SK_UNDER_ASAN 1
#endif
#endif
test::CommandResult run_info_memory_limited(const std::string& path) {
#ifdef SK_UNDER_ASAN
  return test::run_cli("info " + quoted(path));
#else
  return test::run_shell("ulimit -v 4194304; " + quoted(SK_CLI_PATH) + " info " + quoted(path));
#endif
}

// ---------------------------------------------------------------------------------------------

// Control: the generated files are valid, so every rejection below is caused by the corruption.
TEST(BadInputControl, GeneratedQuadLoadsAsGltfAndGlb) {
  const std::string dir = test::make_temp_dir("bad-control");
  for (const std::string& path :
       {write_file(dir + "/quad.gltf", gltf_text(quad_gltf())),
        write_file(dir + "/quad.glb", glb_bytes(quad_gltf()))}) {
    SCOPED_TRACE(path);
    const Document doc = load_document(path);
    EXPECT_EQ(doc.num_vertices(), 4);
    EXPECT_EQ(doc.topology->num_faces(), 1);
    EXPECT_EQ(doc.topology->num_quads(), 1);
    ASSERT_EQ(doc.sculpts.size(), 1u);
    EXPECT_EQ(doc.sculpts[0].name, "lift");
    EXPECT_EQ(doc.sculpt_positions(0)(0, 2), 0.5);
    const test::CommandResult r = test::run_cli("info " + quoted(path));
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
}

// Control for expect_outputs_untouched: with good inputs the same command does write the output,
// so "existing output untouched" below is a real observation.
TEST(BadInputControl, TransferOfGoodFilesReplacesTheOutput) {
  const std::string dir = test::make_temp_dir("bad-control-transfer");
  const std::string good = good_gltf(dir);
  const std::string existing = write_file(dir + "/existing.gltf", kOldOutput);
  const test::CommandResult r = test::run_cli("transfer --source " + quoted(good) + " --target " +
                                              quoted(good) + " -o " + quoted(existing));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(read_file_bytes(existing), kOldOutput);
  EXPECT_EQ(load_document(existing).sculpts.size(), 1u);
}

TEST(BadGltf, GeneratedCorpusIsRejectedWithOneLineNamingTheFile) {
  const std::string dir = test::make_temp_dir("bad-gltf");
  for (const BadCase& c : generated_gltf_cases()) {
    SCOPED_TRACE(c.name + c.extension);
    const std::string path = write_case(dir, c);
    expect_load_error(path, c.fragment);
    expect_error_line(run_info_memory_limited(path), "info", path, c.fragment);
  }
}

TEST(BadGltf, RejectedInputsLeaveOutputsUntouched) {
  const std::string dir = test::make_temp_dir("bad-gltf-outputs");
  for (const BadCase& c : generated_gltf_cases()) {
    if (c.extension == ".glb") continue;  // the output path does not depend on the container
    SCOPED_TRACE(c.name + c.extension);
    expect_outputs_untouched(write_case(dir, c), c.fragment);
  }
}

// Buffer URIs must stay inside the file's folder. A valid buffer is placed where each escaping
// URI points, so following the URI would load successfully: only a refusal passes.
TEST(BadGltf, BufferUrisEscapingTheFolderAreRefused) {
  const std::string root = test::make_temp_dir("bad-uri");
  const std::string dir = root + "/model";
  fs::create_directories(dir);
  const std::string outside = write_file(root + "/outside.bin", quad_gltf().bin);
  fs::create_symlink(outside, dir + "/link.bin");
  const std::vector<std::string> uris = {"../outside.bin", "./../outside.bin", outside,
                                         "file://" + outside, "link.bin", "..%2Foutside.bin",
                                         "../../../../../../../etc/passwd", "/etc/passwd"};
  int k = 0;
  for (const std::string& uri : uris) {
    SCOPED_TRACE(uri);
    Gltf g = quad_gltf();
    g.doc["buffers"][0]["uri"] = uri;
    const std::string path = write_file(dir + "/escape" + std::to_string(k++) + ".gltf",
                                         gltf_text(g));
    expect_load_error(path, "");
    expect_cli_error("info " + quoted(path), path, "");
  }
  // Control: the same buffer inside the folder loads.
  Gltf g = quad_gltf();
  write_file(dir + "/inside.bin", g.bin);
  g.doc["buffers"][0]["uri"] = "inside.bin";
  EXPECT_EQ(load_document(write_file(dir + "/inside.gltf", gltf_text(g))).num_vertices(), 4);
}

// Every prefix of a valid GLB is rejected (the header declares the full length).
TEST(BadGltf, TruncatedGlbIsRejectedAtEveryLength) {
  const std::string dir = test::make_temp_dir("bad-truncated");
  const std::string full = glb_bytes(quad_gltf());
  for (size_t length = 1; length < full.size(); length += (length < 40 ? 1 : 13)) {
    SCOPED_TRACE(length);
    const std::string path =
        write_file(dir + "/cut" + std::to_string(length) + ".glb", full.substr(0, length));
    expect_load_error(path, "");
    if (length % 10 == 0) {
      expect_cli_error("info " + quoted(path), path, "");
    }
  }
}

// The meshes are read in parallel, yet of several bad meshes the one reported is the one a serial
// read meets first: the mesh of the scene's first instance, whatever the mesh indices.
TEST(BadGltf, OfSeveralBadMeshesTheFirstInSceneOrderIsReported) {
  const std::string dir = test::make_temp_dir("bad-several-meshes");
  Gltf g = quad_gltf();
  append<float>(g.bin, {0, 0, INFINITY, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  g.doc["buffers"][0]["byteLength"] = g.bin.size();
  g.doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 112}, {"byteLength", 48}});
  json infinite = g.doc["accessors"][2], short_target = g.doc["accessors"][2];
  infinite["bufferView"] = 3;
  short_target["count"] = 3;
  g.doc["accessors"].push_back(infinite);      // accessor 3
  g.doc["accessors"].push_back(short_target);  // accessor 4
  for (int accessor : {3, 4}) {
    json mesh = g.doc["meshes"][0];
    mesh["primitives"][0]["targets"][0]["POSITION"] = accessor;
    g.doc["meshes"].push_back(mesh);  // mesh 1: a non-finite delta; mesh 2: 3 deltas for 4 vertices
  }
  const auto shown = [&](std::vector<int> meshes, const std::string& name) {
    Gltf scene = g;
    scene.doc["nodes"] = json::array();
    scene.doc["scenes"][0]["nodes"] = json::array();
    for (size_t k = 0; k < meshes.size(); ++k) {
      scene.doc["nodes"].push_back({{"mesh", meshes[k]}, {"translation", {2.0 * k, 0, 0}}});
      scene.doc["scenes"][0]["nodes"].push_back(k);
    }
    return write_file(dir + "/" + name + ".glb", glb_bytes(scene));
  };
  expect_load_error(shown({0, 2, 1}, "short_first"), "morph target has 3 vertices");
  expect_load_error(shown({0, 1, 2, 1}, "infinite_first"), "finite");
  EXPECT_EQ(load_document(shown({0, 0}, "good")).num_vertices(), 8);
}

TEST(BadGltf, GlbHeaderLies) {
  const std::string dir = test::make_temp_dir("bad-glb-header");
  const std::string full = glb_bytes(quad_gltf());
  auto with_u32 = [&](size_t offset, uint32_t value) {
    std::string bytes = full;
    std::memcpy(bytes.data() + offset, &value, 4);
    return bytes;
  };
  const std::map<std::string, std::string> cases = {
      {"total_length_huge", with_u32(8, 0xFFFFFFF0u)},
      {"json_chunk_huge", with_u32(12, 0x7FFFFFF0u)},
      {"json_chunk_zero", with_u32(12, 0)},
      {"bin_chunk_huge", with_u32(full.find(std::string("BIN\0", 4)) - 4, 0xFFFFFFF0u)},
      {"magic_only", "glTF"},
  };
  for (const auto& [name, bytes] : cases) {
    SCOPED_TRACE(name);
    const std::string path = write_file(dir + "/" + name + ".glb", bytes);
    expect_load_error(path, "");
    expect_error_line(run_info_memory_limited(path), "info", path, "");
  }
}

// Exit code 0 or 1 only (no signal), and an error is the one-line message naming the file.
void expect_clean_outcome(const std::string& path) {
  const test::CommandResult r = test::run_cli("info " + quoted(path));
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << "exit " << r.exit_code << ' ' << r.err;
  if (r.exit_code == 1) {
    EXPECT_EQ(r.err.rfind("sculptkit-cli: error: " + path + ": ", 0), 0u) << r.err;
  }
}

// A 100,000-node parent chain must not overflow the stack of a recursive scene traversal.
TEST(BadGltf, DeepNodeChainDoesNotOverflowTheStack) {
  const std::string dir = test::make_temp_dir("bad-deep-nodes");
  Gltf g = quad_gltf();
  const int depth = 100000;
  json nodes = json::array();
  for (int i = 0; i < depth - 1; ++i) nodes.push_back({{"children", {i + 1}}});
  nodes.push_back({{"mesh", 0}});
  g.doc["nodes"] = nodes;
  expect_clean_outcome(write_file(dir + "/deep_nodes.gltf", gltf_text(g)));
}

// Regression (tests/data/bad/deep_nested_extras.gltf): tinygltf converts JSON to its Value type
// recursively, so 20,000 nested arrays in `extras` overflowed the stack (SIGSEGV). The loader
// now refuses JSON nested deeper than 256 levels before tinygltf parses it (.gltf and .glb).
TEST(BadGltf, DeeplyNestedJsonDoesNotOverflowTheStack) {
  const std::string dir = test::make_temp_dir("bad-deep-json");
  const int depth = 100000;
  std::string text = gltf_text(quad_gltf());
  text.insert(text.size() - 1, ",\"extras\":" + std::string(depth, '[') + std::string(depth, ']'));
  const std::string path = write_file(dir + "/deep_extras.gltf", text);
  expect_cli_error("info " + quoted(path), path, "nested");
  Gltf g = quad_gltf();
  g.doc["extras"] = json::parse(std::string(300, '[') + std::string(300, ']'));
  const std::string glb = write_file(dir + "/deep_extras.glb", glb_bytes(g));
  expect_cli_error("info " + quoted(glb), glb, "nested");
  expect_clean_outcome(test::source_dir() + "/tests/data/bad/deep_nested_extras.gltf");
  // Brackets inside strings do not count: 300 of them in a name still load.
  Gltf named = quad_gltf();
  named.doc["meshes"][0]["name"] = std::string(300, '[');
  EXPECT_EQ(load_document(write_file(dir + "/brackets.gltf", gltf_text(named))).num_vertices(), 4);
}

// Regression: an empty .glb made tinygltf throw std::out_of_range, which escaped load_document
// as a non-sk::Error ("sculptkit-cli: error: vector::_M_range_check ..." without the file name).
TEST(BadGltf, EmptyGlbIsRejectedNamingTheFile) {
  const std::string dir = test::make_temp_dir("bad-empty-glb");
  const std::string path = write_file(dir + "/empty.glb", "");
  expect_load_error(path, "empty");
  expect_cli_error("info " + quoted(path), path, "empty");
}

// Regression: a POSITION accessor of unsigned shorts (not normalized, no KHR_mesh_quantization)
// was accepted and decoded as coordinates; glTF requires float POSITION.
TEST(BadGltf, NonFloatPositionIsRejected) {
  const std::string dir = test::make_temp_dir("bad-position-type");
  for (int type : {5121, 5123, 5125}) {
    SCOPED_TRACE(type);
    Gltf g = quad_gltf();
    set_accessor(g, 1, "componentType", type);
    const std::string path = write_file(dir + "/position" + std::to_string(type) + ".gltf",
                                         gltf_text(g));
    expect_load_error(path, "float");
    expect_cli_error("info " + quoted(path), path, "float");
  }
}

// ---------------------------------------------------------------------------------------------
// Debian's assimp-testmodels: malformed files are rejected; files whose only defects are in
// fields sculptkit does not use (materials, names) load with the right geometry.

TEST(BadGltf, AssimpMalformedFilesAreRejected) {
  const std::vector<std::pair<std::string, std::string>> files = {
      {"glTF2/IndexOutOfRange/IndexOutOfRange.gltf", "index"},
      {"glTF2/IndexOutOfRange/AllIndicesOutOfRange.gltf", "index"},
      {"glTF2/MissingBin/BoxTextured.gltf", "boxtextured0.bin"},
      {"glTF2/SchemaFailures/sceneWrongType.gltf", ""},
      {"glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "finite"},
      {"glTF2/IncorrectVertexArrays/Cube.gltf", ""},
      {"glTF2/RecursiveNodes/RecursiveNodes.gltf", "node"},
      {"glTF2/TestNoRootNode/SceneWithoutNodes.gltf", "mesh"},
      {"glTF2/TestNoRootNode/NoScene.gltf", "mesh"},
      {"glTF2/wrongTypes/badArray.gltf", ""},
      {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_00.gltf", "triangle"},
      {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_01.gltf", "triangle"},
      {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_02.gltf", "triangle"},
      {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_03.gltf", "triangle"},
      {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_07.gltf", "triangle"},
      {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_08.gltf", "triangle"},
      {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_09.gltf", "triangle"},
      {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_10.gltf", "triangle"},
      {"invalid/empty.obj", "empty"},
      {"invalid/malformed.obj", "index"},
  };
  for (const auto& [file, fragment] : files) {
    const std::string path = kAssimp + "/" + file;
    SCOPED_TRACE(path);
    ASSERT_TRUE(fs::exists(path)) << "assimp-testmodels missing (scripts/install-deps.sh)";
    expect_load_error(path, fragment);
    expect_cli_error("info " + quoted(path), path, fragment);
  }
  expect_outputs_untouched(kAssimp + "/glTF2/IndexOutOfRange/IndexOutOfRange.gltf", "index");
  expect_outputs_untouched(kAssimp + "/glTF2/MissingBin/BoxTextured.gltf", "");
}

TEST(BadGltf, AssimpFilesWithDefectsOutsideTheMeshLoad) {
  // wrongTypes/*: a wrong JSON type in a material or name; BoxBadNormals: bad normals only.
  for (const std::string file : {"wrongTypes/badExtension.gltf", "wrongTypes/badNumber.gltf",
                                 "wrongTypes/badObject.gltf", "wrongTypes/badString.gltf",
                                 "wrongTypes/badUint.gltf",
                                 "BoxBadNormals-glTF-Binary/BoxBadNormals.glb"}) {
    const std::string path = kAssimp + "/glTF2/" + file;
    SCOPED_TRACE(path);
    const Document doc = load_document(path);
    EXPECT_EQ(doc.num_vertices(), 8);  // the box, welded
    EXPECT_EQ(doc.topology->num_quads(), 6);
  }
  // Strips and fans from the Asset Generator: one quad over four vertices.
  for (int k : {4, 5, 11, 12}) {
    char name[96];
    std::snprintf(name, sizeof(name),
                  "/glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_%02d.gltf", k);
    SCOPED_TRACE(name);
    const Document doc = load_document(kAssimp + name);
    EXPECT_EQ(doc.num_vertices(), 4);
    EXPECT_EQ(doc.topology->num_faces() * 2 - doc.topology->num_triangles(), 2);
  }
  // malformed2.obj: an empty `f` line (skipped with a warning) and an unknown material.
  const test::CommandResult r = test::run_cli("info " + quoted(kAssimp + "/invalid/malformed2.obj"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("skipped"), std::string::npos) << r.out;
}

// ---------------------------------------------------------------------------------------------
// OBJ

const char* const kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

struct ObjCase {
  std::string name;
  std::string text;
  std::string fragment;
};

std::string utf16le(const std::string& ascii) {
  std::string out = "\xFF\xFE";
  for (char c : ascii) {
    out += c;
    out += '\0';
  }
  return out;
}

std::string utf16be(const std::string& ascii) {
  std::string out = "\xFE\xFF";
  for (char c : ascii) {
    out += '\0';
    out += c;
  }
  return out;
}

std::vector<ObjCase> bad_obj_cases() {
  const std::string tri = kTriangleObj;
  return {
      {"index_too_large", tri + "f 1 2 4\n", "index"},
      {"index_zero", tri + "f 0 1 2\n", "index"},
      {"negative_index_too_far", tri + "f -1 -2 -4\n", "index"},
      {"index_overflow", tri + "f 1 2 99999999999999999999\n", ""},
      {"index_garbage", tri + "f 1 2 x\n", ""},
      {"nan_coordinate", "v 0 nan 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", ""},
      {"inf_coordinate", "v 0 0 inf\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", ""},
      {"overflowing_coordinate", "v 0 0 1e999\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", ""},
      {"two_coordinates", "v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", ""},
      {"lines_only", tri + "l 1 2\nl 2 3\n", ""},
      {"points_only", tri + "p 1 2 3\n", ""},
      {"vertices_only", tri, ""},
      {"empty", "", "empty"},
      {"comments_only", "# nothing\n\n   \n", ""},
      {"utf16le", utf16le(tri + "f 1 2 3\n"), ""},
      {"utf16be", utf16be(tri + "f 1 2 3\n"), ""},
      {"binary_garbage", std::string("\x7f" "ELF\x02\x01\x01\0\0\0", 10) + std::string(64, '\xff'), ""},
  };
}

TEST(BadObj, MalformedFilesAreRejectedWithOneLineNamingTheFile) {
  const std::string dir = test::make_temp_dir("bad-obj");
  for (const ObjCase& c : bad_obj_cases()) {
    SCOPED_TRACE(c.name);
    const std::string path = write_file(dir + "/" + c.name + ".obj", c.text);
    expect_load_error(path, c.fragment);
    expect_cli_error("info " + quoted(path), path, c.fragment);
  }
}

// OBJ route of `transfer`: a bad source rest leaves the output folder exactly as it was.
TEST(BadObj, RejectedInputsLeaveOutputsUntouched) {
  const std::string dir = test::make_temp_dir("bad-obj-outputs");
  const std::string out_dir = dir + "/out";
  fs::create_directories(out_dir);
  const std::string good = write_file(dir + "/pose.obj", std::string(kTriangleObj) + "f 1 2 3\n");
  const std::string existing = write_file(out_dir + "/pose.obj", kOldOutput);
  for (const ObjCase& c : bad_obj_cases()) {
    SCOPED_TRACE(c.name);
    const std::string bad = write_file(dir + "/" + c.name + ".obj", c.text);
    expect_cli_error("transfer --source-rest " + quoted(bad) + " --sculpt " + quoted(good) +
                         " --target-rest " + quoted(good) + " --out-dir " + quoted(out_dir),
                     bad, c.fragment);
    EXPECT_EQ(read_file_bytes(existing), kOldOutput);
    EXPECT_EQ(folder_listing(out_dir), std::set<std::string>{"pose.obj"});
  }
}

TEST(BadObj, MissingMtllibWarnsAndLoads) {
  const std::string dir = test::make_temp_dir("obj-mtllib");
  const std::string path = write_file(
      dir + "/m.obj", "mtllib not_there.mtl\nusemtl skin\n" + std::string(kTriangleObj) + "f 1 2 3\n");
  const Document doc = load_document(path);
  EXPECT_EQ(doc.topology->num_faces(), 1);
  ASSERT_FALSE(doc.warnings.empty());
  EXPECT_NE(doc.warnings.front().find("not_there.mtl"), std::string::npos) << doc.warnings.front();
  const test::CommandResult r = test::run_cli("info " + quoted(path));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE((r.out + r.err).find("not_there.mtl"), std::string::npos) << r.out << r.err;
}

// ---------------------------------------------------------------------------------------------
// Geometry that is legal in a file but awkward for solvers: loads, with a warning where the mesh
// is not a clean manifold.

struct GeometryCase {
  std::string name;
  std::string obj;
  bool expect_warning;
};

std::string grid_obj(int components) {
  std::ostringstream out;
  for (int c = 0; c < components; ++c)
    out << "v " << 2 * c << " 0 0\nv " << 2 * c + 1 << " 0 0\nv " << 2 * c + 1 << " 1 0\nv "
        << 2 * c << " 1 0\n";
  for (int c = 0; c < components; ++c)
    out << "f " << 4 * c + 1 << ' ' << 4 * c + 2 << ' ' << 4 * c + 3 << ' ' << 4 * c + 4 << '\n';
  return out.str();
}

std::vector<GeometryCase> geometry_cases() {
  const std::string quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
  return {
      {"non_manifold_edge", quad + "v 0.5 0.5 1\nv 0.5 0.5 -1\nf 1 2 3 4\nf 1 2 5\nf 2 1 6\n", true},
      {"duplicate_faces", quad + "f 1 2 3 4\nf 1 2 3 4\n", true},
      {"zero_area_face", quad + "v 2 0 0\nf 1 2 3 4\nf 1 2 5\n", false},
      {"isolated_vertices", quad + "v 5 5 5\nv 6 6 6\nf 1 2 3 4\n", true},
      {"inconsistent_orientation", quad + "v 2 0 0\nv 2 1 0\nf 1 2 3 4\nf 2 3 6 5\n", true},
      {"hundreds_of_components", grid_obj(300), false},
  };
}

TEST(BadGeometry, LoadsWithWarningsInsteadOfFailing) {
  const std::string dir = test::make_temp_dir("bad-geometry");
  for (const GeometryCase& c : geometry_cases()) {
    SCOPED_TRACE(c.name);
    const std::string path = write_file(dir + "/" + c.name + ".obj", c.obj);
    const Document doc = load_document(path);
    EXPECT_TRUE(doc.rest.allFinite());
    if (c.expect_warning) {
      EXPECT_FALSE(doc.warnings.empty()) << "no warning for " << c.name;
    }
    const test::CommandResult r = test::run_cli("info " + quoted(path));
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_EQ(load_document(dir + "/hundreds_of_components.obj").topology->num_components(), 300);
}

// Transfer between characters with different connectivity names both files and the difference.
TEST(BadInput, MismatchedConnectivityNamesBothFiles) {
  const std::string dir = test::make_temp_dir("bad-mismatch");
  const std::string source = good_gltf(dir);
  const std::string target = write_file(dir + "/other.obj", grid_obj(2));
  const std::string out = dir + "/out.gltf";
  const test::CommandResult r = test::run_cli("transfer --source " + quoted(source) +
                                              " --target " + quoted(target) + " -o " + quoted(out));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(source), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(target), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(lower(r.err).find("face"), std::string::npos) << "no first difference: " << r.err;
  EXPECT_FALSE(fs::exists(out));

  // OBJ route: a sculpt whose faces differ from its rest (same vertex count, one face rewired).
  const std::string rest = write_file(dir + "/rest.obj", grid_obj(2));
  std::string rewired = grid_obj(2);
  rewired.replace(rewired.rfind("f 5 6 7 8"), 9, "f 5 6 8 7");
  const std::string sculpt = write_file(dir + "/sculpt.obj", rewired);
  const std::string out_dir = dir + "/out";
  fs::create_directories(out_dir);
  const test::CommandResult o = test::run_cli(
      "transfer --source-rest " + quoted(rest) + " --sculpt " + quoted(sculpt) + " --target-rest " +
      quoted(rest) + " --out-dir " + quoted(out_dir));
  EXPECT_EQ(o.exit_code, 1) << o.err;
  EXPECT_NE(o.err.find(rest), std::string::npos) << o.err;
  EXPECT_NE(o.err.find(sculpt), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("face 1"), std::string::npos) << "first differing face is 1: " << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  EXPECT_TRUE(folder_listing(out_dir).empty());
}

// Committed fixed files (fuzzer reproducers): none may crash the loader. Files named open_bug_*
// reproduce a bug not fixed yet; their own DISABLED_ test above runs them.
TEST(BadInput, CommittedCorpusFilesAreHandled) {
  const std::string folder = test::source_dir() + "/tests/data/bad";
  int files = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string ext = entry.path().extension();
    if (ext != ".obj" && ext != ".gltf" && ext != ".glb") continue;
    if (entry.path().filename().string().rfind("open_bug_", 0) == 0) continue;
    ++files;
    SCOPED_TRACE(entry.path().string());
    const std::string path = entry.path().string();
    const test::CommandResult r = test::run_cli("info " + quoted(path));
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.exit_code << ' ' << r.err;
    if (r.exit_code == 1) {
      EXPECT_EQ(r.err.rfind("sculptkit-cli: error: " + path + ": ", 0), 0u);
    }
  }
  EXPECT_GT(files, 0);
}

}  // namespace
}  // namespace sk
