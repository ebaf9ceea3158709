#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "core/base/atomic_file.h"
#include "core/base/error.h"
#include "core/io/gltf/accessor.h"
#include "core/io/gltf/gltf.h"
#include "core/io/gltf/json_keep.h"
#include "core/io/gltf/quads.h"
#include "core/io/gltf/source.h"
#include "core/io/gltf/weld.h"
#include "core/io/io.h"
#include "core/mesh/primitives.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

namespace fs = std::filesystem;

const std::string kAssimp = "/usr/share/assimp/models/glTF2";
const std::string kMorphCube =
    kAssimp + "/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf";

double max_difference(const Positions& a, const Positions& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

TEST(GltfRead, AnimatedMorphCubeNamesWeldAndQuads) {
  Document doc = load_document(kMorphCube);
  ASSERT_EQ(doc.sculpts.size(), 2u);
  EXPECT_EQ(doc.sculpts[0].name, "thin");
  EXPECT_EQ(doc.sculpts[1].name, "angle");
  EXPECT_EQ(doc.num_vertices(), 8);  // 24 split corners of a cube
  EXPECT_EQ(doc.gltf->file_vertex_count, 24);
  EXPECT_EQ(doc.topology->num_quads(), 6);
  EXPECT_EQ(doc.topology->num_boundary_loops(), 0);
  EXPECT_TRUE(doc.topology->non_manifold_faces().empty());
  EXPECT_GT(max_difference(doc.sculpt_positions(0), doc.rest), 1e-3);
}

// read → write → read keeps the file's vertex layout, names and deltas (glb and gltf).
TEST(GltfRoundTrip, KeepsLayoutNamesAndDeltas) {
  const std::string dir = test::make_temp_dir("gltf-roundtrip");
  Document doc = load_document(kMorphCube);
  test::edit_sculpt(doc, 1, [&](Positions& p) { p.row(3) += Eigen::RowVector3d(0.001, -0.002, 0.003); });
  doc.add_sculpt("added", doc.rest);
  test::edit_sculpt(doc, static_cast<int>(doc.sculpts.size()) - 1, [&](Positions& p) { p.col(2).array() += 0.01; });
  for (const std::string ext : {".glb", ".gltf"}) {
    SCOPED_TRACE(ext);
    const std::string out = dir + "/cube" + ext;
    save_document(doc, out);
    test::expect_valid_gltf(out);
    Document back = load_document(out);
    ASSERT_EQ(back.num_vertices(), doc.num_vertices());
    EXPECT_TRUE(back.topology->same_connectivity(*doc.topology));
    EXPECT_EQ(back.gltf->file_vertex_count, 24);
    ASSERT_EQ(back.gltf->primitives.size(), doc.gltf->primitives.size());
    EXPECT_EQ(back.gltf->primitives[0].to_document, doc.gltf->primitives[0].to_document);
    EXPECT_LT(max_difference(back.gltf->primitives[0].file_positions,
                             doc.gltf->primitives[0].file_positions), 1e-7);
    ASSERT_EQ(back.sculpts.size(), 3u);
    for (size_t s = 0; s < 3; ++s) {
      EXPECT_EQ(back.sculpts[s].name, doc.sculpts[s].name);
      EXPECT_LT(max_difference(back.sculpt_positions(s) - back.rest,
                               doc.sculpt_positions(s) - doc.rest), 1e-6);
    }
    // Materials, nodes and the scene survive; mode and min/max are written.
    const tinygltf::Model& m = back.gltf->model;
    EXPECT_EQ(m.materials.size(), doc.gltf->model.materials.size());
    EXPECT_EQ(m.nodes.size(), doc.gltf->model.nodes.size());
    const auto& prim = m.meshes[0].primitives[0];
    EXPECT_EQ(prim.mode, TINYGLTF_MODE_TRIANGLES);
    EXPECT_EQ(m.meshes[0].weights, std::vector<double>(3, 0.0));
    EXPECT_EQ(m.accessors[prim.attributes.at("POSITION")].minValues.size(), 3u);
    for (const auto& target : prim.targets)
      EXPECT_EQ(m.accessors[target.at("POSITION")].maxValues.size(), 3u);
  }
}

// Every accessor of a written file is used: the replaced vertex data does not linger.
TEST(GltfWrite, KeepsAnimationWhenTargetsMatchAndDropsUnusedData) {
  const std::string dir = test::make_temp_dir("gltf-anim");
  Document doc = load_document(kMorphCube);
  const size_t input_bytes = doc.gltf->model.buffers[0].data.size();
  test::edit_sculpt(doc, 0, [&](Positions& p) { p.row(0) *= 1.5; });  // same names: the weight animation still fits
  save_document(doc, dir + "/same.glb");
  test::expect_valid_gltf(dir + "/same.glb");
  Document same = load_document(dir + "/same.glb");
  const tinygltf::Model& m = same.gltf->model;
  EXPECT_EQ(m.animations.size(), doc.gltf->model.animations.size());
  EXPECT_LE(m.buffers[0].data.size(), input_bytes);  // targets lost NORMAL/TANGENT, no leftovers
  std::vector<char> used(m.accessors.size(), 0);
  for (const auto& mesh : m.meshes)
    for (const auto& prim : mesh.primitives) {
      for (const auto& [name, a] : prim.attributes) used[a] = 1;
      if (prim.indices >= 0) used[prim.indices] = 1;
      for (const auto& target : prim.targets)
        for (const auto& [name, a] : target) used[a] = 1;
    }
  for (const auto& animation : m.animations)
    for (const auto& sampler : animation.samplers) used[sampler.input] = used[sampler.output] = 1;
  EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0);
  EXPECT_LT(max_difference(same.sculpt_positions(0), doc.sculpt_positions(0)), 1e-7);

  doc.sculpts.pop_back();  // one target fewer: the weight animation keeps the other target's values
  save_document(doc, dir + "/fewer.gltf");
  test::expect_valid_gltf(dir + "/fewer.gltf");
  Document fewer = load_document(dir + "/fewer.gltf");
  EXPECT_EQ(fewer.sculpts.size(), 1u);
  ASSERT_EQ(fewer.gltf->model.animations.size(), 1u);
  const auto& input = doc.gltf->model;
  const auto& kept = fewer.gltf->model.animations[0].samplers[0];
  const AccessorValues before = read_accessor(input, input.animations[0].samplers[0].output, "in");
  const AccessorValues after = read_accessor(fewer.gltf->model, kept.output, "out");
  ASSERT_EQ(after.values.size() * 2, before.values.size());
  for (size_t k = 0; k < after.values.size(); ++k) EXPECT_EQ(after.values[k], before.values[2 * k]);
}

TEST(GltfWrite, SkinnedSceneKeepsSkinNodesAndJoints) {
  const std::string dir = test::make_temp_dir("gltf-skin");
  Document doc = load_document(kAssimp + "/simple_skin/simple_skin.gltf");
  doc.add_sculpt("bulge", doc.rest * 1.1);
  save_document(doc, dir + "/skin.glb");
  test::expect_valid_gltf(dir + "/skin.glb");
  Document back = load_document(dir + "/skin.glb");
  const auto& a = doc.gltf->model;
  const auto& b = back.gltf->model;
  ASSERT_EQ(b.skins.size(), a.skins.size());
  EXPECT_EQ(b.skins[0].joints, a.skins[0].joints);
  EXPECT_EQ(b.nodes.size(), a.nodes.size());
  EXPECT_EQ(b.animations.size(), a.animations.size());  // node animations, not weights
  EXPECT_TRUE(b.meshes[0].primitives[0].attributes.count("JOINTS_0"));
  EXPECT_TRUE(back.topology->same_connectivity(*doc.topology));
  ASSERT_EQ(back.sculpts.size(), 1u);
  EXPECT_LT(max_difference(back.sculpt_positions(0), doc.rest * 1.1), 1e-6);
}

TEST(GltfWrite, NormalDeltasWhereTheBaseHasNormals) {
  const std::string dir = test::make_temp_dir("gltf-normals");
  Document doc = load_document(kMorphCube);
  SaveOptions normals;
  normals.normal_deltas = true;
  save_document(doc, dir + "/normals.glb", normals);
  test::expect_valid_gltf(dir + "/normals.glb");
  Document back = load_document(dir + "/normals.glb");
  const auto& m = back.gltf->model;
  const auto& prim = m.meshes[0].primitives[0];
  ASSERT_TRUE(prim.attributes.count("NORMAL"));
  ASSERT_EQ(prim.targets.size(), 2u);
  for (const auto& target : prim.targets) {
    ASSERT_TRUE(target.count("NORMAL"));
    EXPECT_EQ(m.accessors[target.at("NORMAL")].count, m.accessors[prim.attributes.at("POSITION")].count);
  }
  // A generated grid has no NORMAL attribute until the writer adds one with the deltas.
  Mesh grid = make_quad_grid(3, 3);
  Document plain;
  plain.topology = grid.topology;
  plain.rest = grid.positions;
  Positions bent = plain.rest;
  bent(5, 2) += 0.5;
  plain.add_sculpt("bend", bent);
  save_document(plain, dir + "/grid.gltf", normals);
  test::expect_valid_gltf(dir + "/grid.gltf");
  Document grid_back = load_document(dir + "/grid.gltf");
  const auto& gp = grid_back.gltf->model.meshes[0].primitives[0];
  EXPECT_TRUE(gp.attributes.count("NORMAL"));
  EXPECT_TRUE(gp.targets[0].count("NORMAL"));
  EXPECT_LT(max_difference(grid_back.sculpt_positions(0), bent), 1e-7);
}

// External textures stay where they are: the written file points at them from its own folder.
TEST(GltfWrite, ExternalImageUrisFollowTheOutputFolder) {
  const std::string input = kAssimp + "/BoxTextured-glTF/BoxTextured.gltf";
  Document doc = load_document(input);
  ASSERT_EQ(doc.gltf->model.images.size(), 1u);
  const std::string dir = test::make_temp_dir("gltf-images");
  save_document(doc, dir + "/box.gltf");
  test::expect_valid_gltf(dir + "/box.gltf");
  Document back = load_document(dir + "/box.gltf");
  const std::string uri = back.gltf->model.images[0].uri;
  EXPECT_TRUE(fs::exists(fs::path(dir) / uri)) << uri;
  EXPECT_TRUE(fs::equivalent(fs::path(dir) / uri, fs::path(input).parent_path() / doc.gltf->model.images[0].uri));
  EXPECT_EQ(back.gltf->model.textures.size(), doc.gltf->model.textures.size());
  EXPECT_EQ(back.gltf->model.materials.size(), doc.gltf->model.materials.size());
}

Document ict_with_sculpts(const std::vector<std::string>& names) {
  Document doc = load_document(test::ict_dir() + "/generic_neutral_mesh.obj");
  for (const std::string& name : names)
    doc.add_sculpt(name, load_document(test::ict_dir() + "/" + name + ".obj").rest);
  return doc;
}

// An OBJ document becomes a fresh scene whose FB_ngon fans give back the exact polygons.
TEST(GltfWrite, ObjDocumentRoundTripsQuadsExactly) {
  const std::string dir = test::make_temp_dir("gltf-ict");
  Document doc = ict_with_sculpts({"jawOpen", "eyeBlink_L"});
  doc.add_sculpt("nudge", doc.rest);
  test::edit_sculpt(doc, static_cast<int>(doc.sculpts.size()) - 1, [&](Positions& p) { p.row(100) += Eigen::RowVector3d(0.1, 0.2, 0.3); });
  SaveOptions sparse;
  sparse.sparse = true;
  for (const std::string ext : {".glb", ".gltf"}) {
    SCOPED_TRACE(ext);
    save_document(doc, dir + "/ict" + ext, sparse);
    test::expect_valid_gltf(dir + "/ict" + ext);
    Document back = load_document(dir + "/ict" + ext);
    ASSERT_EQ(back.num_vertices(), 26719);
    EXPECT_TRUE(back.topology->same_connectivity(*doc.topology));
    EXPECT_EQ(back.topology->num_quads(), 25836);
    EXPECT_LT(max_difference(back.rest, doc.rest), 1e-5);  // float32 of ~30 cm coordinates
    ASSERT_EQ(back.sculpts.size(), 3u);
    EXPECT_EQ(back.sculpts[0].name, "jawOpen");
    EXPECT_EQ(back.sculpts[1].name, "eyeBlink_L");
    // ICT's sculpts move most vertices a little (dense); "nudge" moves one (sparse), and every
    // vertex it leaves alone reads back exactly at rest.
    const auto& m = back.gltf->model;
    const auto& targets = m.meshes[0].primitives[0].targets;
    EXPECT_FALSE(m.accessors[targets[0].at("POSITION")].sparse.isSparse);
    EXPECT_TRUE(m.accessors[targets[2].at("POSITION")].sparse.isSparse);
    EXPECT_EQ(m.accessors[targets[2].at("POSITION")].sparse.count, 1);
    const Positions nudge = back.sculpt_positions(2);
    for (int v = 0; v < doc.num_vertices(); ++v) {
      if (v != 100) {
        ASSERT_TRUE(nudge.row(v) == back.rest.row(v)) << v;
      }
    }
    for (size_t s = 0; s < 3; ++s)
      EXPECT_LT(max_difference(back.sculpt_positions(s) - back.rest,
                               doc.sculpt_positions(s) - doc.rest), 1e-5);
    // Second generation: exact to 1e-6 since everything is float already.
    save_document(back, dir + "/ict2" + ext);
    test::expect_valid_gltf(dir + "/ict2" + ext);
    Document again = load_document(dir + "/ict2" + ext);
    EXPECT_TRUE(again.topology->same_connectivity(*doc.topology));
    for (size_t s = 0; s < 3; ++s)
      EXPECT_LT(max_difference(again.sculpt_positions(s) - again.rest,
                               back.sculpt_positions(s) - back.rest), 1e-6);
  }
}

// The file's float deltas, decoded again from the model's buffers (file_welded_deltas), are what a
// write re-encodes an unedited target from: a sparse write of dense targets, another sculpt edited,
// gives back every delta of the file bit for bit, and the document reads back identical.
TEST(GltfRoundTrip, UneditedDeltasAreWrittenBackBitForBit) {
  const std::string dir = test::make_temp_dir("gltf-delta-bits");
  Document doc = ict_with_sculpts({"jawOpen", "eyeBlink_L"});
  doc.add_sculpt("nudge", doc.rest);
  test::edit_sculpt(doc, static_cast<int>(doc.sculpts.size()) - 1, [&](Positions& p) { p.row(100) += Eigen::RowVector3d(0.1234567, -2.0 / 3.0, 1e-3 / 7.0); });
  save_document(doc, dir + "/dense.glb");
  Document first = load_document(dir + "/dense.glb");
  test::edit_sculpt(first, 1, [&](Positions& p) { p.row(7) += Eigen::RowVector3d(0.01, 0, 0); });
  SaveOptions sparse;
  sparse.sparse = true;
  save_document(first, dir + "/sparse.glb", sparse);
  const Document back = load_document(dir + "/sparse.glb");
  const auto target = [](const Document& d, int k) {
    return d.gltf->model.meshes[0].primitives[0].targets[static_cast<size_t>(k)].at("POSITION");
  };
  ASSERT_FALSE(first.gltf->model.accessors[target(first, 2)].sparse.isSparse);
  EXPECT_TRUE(back.gltf->model.accessors[target(back, 2)].sparse.isSparse);  // re-encoded
  for (int k : {0, 2}) {
    SCOPED_TRACE(first.sculpts[k].name);
    EXPECT_EQ(read_accessor(back.gltf->model, target(back, k), "back").values,
              read_accessor(first.gltf->model, target(first, k), "first").values);
    EXPECT_TRUE(back.sculpt_positions(k) == first.sculpt_positions(k));
  }
}

// A quad sphere as a document whose rest is exact in float, so that a glTF round trip keeps it.
Document float_sphere_document(int resolution) {
  const Mesh sphere = make_quad_sphere(resolution);
  Document doc;
  doc.topology = sphere.topology;
  doc.rest = sphere.positions.cast<float>().cast<double>();
  return doc;
}

// A rig's worth of targets (more than the cores that decode them): each of 300 shapes moves its
// own band of a quad sphere by its own delta. Floats throughout (rest and deltas), so each read is
// exact: the names and order of the targets, and every sculpt bit for bit, after a write and
// after a second write with one sculpt edited.
TEST(GltfRoundTrip, ThreeHundredShapesKeepOrderNamesAndEveryBit) {
  const std::string dir = test::make_temp_dir("gltf-300");
  Document doc = float_sphere_document(6);
  for (int k = 0; k < 300; ++k) {
    Positions x = doc.rest;
    for (int v = k % 50; v < doc.num_vertices(); v += 50)
      x.row(v) += Eigen::RowVector3f(0.01f * static_cast<float>(k % 7 + 1), -1e-3f * static_cast<float>(k), 0.5f / static_cast<float>(k + 1)).cast<double>();
    doc.add_sculpt("shape" + std::to_string(k), x);
  }
  save_document(doc, dir + "/rig.glb");
  Document first = load_document(dir + "/rig.glb");
  ASSERT_EQ(first.num_vertices(), doc.num_vertices());
  EXPECT_TRUE(first.rest == doc.rest);
  ASSERT_EQ(first.sculpts.size(), doc.sculpts.size());
  for (size_t k = 0; k < doc.sculpts.size(); ++k) {
    ASSERT_EQ(first.sculpts[k].name, doc.sculpts[k].name);
    ASSERT_TRUE(first.sculpt_positions(k) == doc.sculpt_positions(k)) << k;
  }
  test::edit_sculpt(first, 150, [&](Positions& p) { p.row(3) += Eigen::RowVector3d(0.25, 0, 0); });
  save_document(first, dir + "/edited.glb");
  const Document back = load_document(dir + "/edited.glb");
  ASSERT_EQ(back.sculpts.size(), first.sculpts.size());
  for (size_t k = 0; k < first.sculpts.size(); ++k) {
    ASSERT_EQ(back.sculpts[k].name, first.sculpts[k].name);
    ASSERT_TRUE(back.sculpt_positions(k) == first.sculpt_positions(k)) << k;
  }
}

// A .glb's binary chunk reaches the model's first buffer whole, whether the parse was given a
// stand-in for it (a plain GLB) or the chunk itself (an image in a buffer view, which the parse
// reads), and both give the same document.
TEST(GltfRead, GlbBinaryChunkIsTheFirstBufferWhetherOrNotItWasStoodIn) {
  const std::string dir = test::make_temp_dir("gltf-stand-in");
  Document doc = float_sphere_document(4);
  Positions x = doc.rest;
  x.row(5) += Eigen::RowVector3d(0.125, -0.5, 0.25);
  doc.add_sculpt("bulge", x);
  save_document(doc, dir + "/plain.glb");
  const std::string plain = read_file_bytes(dir + "/plain.glb");
  nlohmann::json json = nlohmann::json::parse(split_gltf(plain, "plain.glb").json);
  json["images"] = nlohmann::json::array({{{"bufferView", 0}, {"mimeType", "image/png"}}});
  const std::string binary(split_gltf(plain, "plain.glb").binary);
  write_file_atomic(dir + "/image.glb", join_glb(json.dump(), binary));
  const size_t length = json["buffers"][0]["byteLength"].get<size_t>();
  const Document stood_in = load_document(dir + "/plain.glb"), parsed = load_document(dir + "/image.glb");
  for (const Document* read : {&stood_in, &parsed}) {
    const std::vector<unsigned char>& buffer = read->gltf->model.buffers[0].data;
    ASSERT_EQ(buffer.size(), length);
    EXPECT_EQ(std::memcmp(buffer.data(), binary.data(), length), 0);
    EXPECT_TRUE(read->rest == doc.rest);
    ASSERT_EQ(read->sculpts.size(), 1u);
    EXPECT_TRUE(read->sculpt_positions(0) == x);
  }
  EXPECT_EQ(parsed.gltf->model.images.size(), 1u);
}

TEST(GltfWrite, RefusesToOverwriteInput) {
  const std::string dir = test::make_temp_dir("gltf-overwrite");
  fs::copy_file(kMorphCube, dir + "/cube.gltf");
  fs::copy_file(fs::path(kMorphCube).replace_extension(".bin"), dir + "/AnimatedMorphCube.bin");
  Document doc = load_document(dir + "/cube.gltf");
  const std::string before = read_file_bytes(dir + "/cube.gltf");
  EXPECT_THROW(save_document(doc, dir + "/cube.gltf"), Error);
  EXPECT_EQ(read_file_bytes(dir + "/cube.gltf"), before);
}

TEST(GltfWeld, MergesOnlyEqualPositionAndDeltas) {
  // Vertices 0,1 share position and delta; 2 shares position with 0 but not the delta; 3 unused.
  const std::vector<double> keys = {0, 0, 0, 1, 0, 0,  0, 0, 0, 1, 0, 0,
                                    0, 0, 0, 2, 0, 0,  -0.0, 0, 0, 1, 0, 0};
  WeldMap map = weld_equal_keys(keys, 6, {1, 1, 1, 0});
  EXPECT_EQ(map.num_welded, 2);
  EXPECT_EQ(map.welded, (std::vector<int>{0, 0, 1, -1}));
  WeldMap signed_zero = weld_equal_keys(keys, 6, {1, 0, 0, 1});
  EXPECT_EQ(signed_zero.welded, (std::vector<int>{0, -1, -1, 0}));
}

// Welding on positions and then splitting by each target's rows gives the weld of the whole key
// table (position + every delta), numbering included, on keys drawn from a few values so that
// equal positions with different deltas, and −0 against +0, are common.
TEST(GltfWeld, SplittingByEachTargetEqualsWeldingTheWholeKey) {
  std::mt19937 random(7);
  const float values[] = {0.0f, -0.0f, 1.0f, 0.5f};
  const auto pick = [&] { return values[random() % 4]; };
  for (int trial = 0; trial < 20; ++trial) {
    const size_t count = 200, targets = 3, key_size = 3 * (1 + targets);
    std::vector<double> keys(count * key_size);
    std::vector<std::vector<float>> deltas(targets, std::vector<float>(3 * count));
    std::vector<char> use(count);
    for (size_t i = 0; i < count; ++i) {
      use[i] = random() % 5 != 0;
      for (size_t c = 0; c < 3; ++c) keys[i * key_size + c] = pick();
      for (size_t t = 0; t < targets; ++t)
        for (size_t c = 0; c < 3; ++c)
          keys[i * key_size + 3 + 3 * t + c] = deltas[t][3 * i + c] = random() % 3 ? 0.0f : pick();
    }
    std::vector<double> positions(3 * count);
    for (size_t i = 0; i < count; ++i)
      for (size_t c = 0; c < 3; ++c) positions[3 * i + c] = keys[i * key_size + c];
    WeldMap split = weld_equal_keys(positions, 3, use);
    for (const auto& rows : deltas) split_welds_by_rows(split, rows);
    const WeldMap whole = weld_equal_keys(keys, static_cast<int>(key_size), use);
    EXPECT_EQ(split.num_welded, whole.num_welded);
    EXPECT_EQ(split.welded, whole.welded);
  }
}

TEST(GltfQuads, FanDecodingAndEncodingAreInverse) {
  // A pentagon, a quad and a triangle; the quad starts at the pentagon's anchor.
  Topology t(8, {{0, 1, 2, 3, 4}, {0, 4, 5, 6}, {6, 5, 7}});
  std::vector<int> rotated;
  auto tris = encode_ngon_fans(t, &rotated);
  ASSERT_EQ(tris.size(), 3u + 2u + 1u);
  EXPECT_EQ(rotated, std::vector<int>{1});
  auto faces = decode_ngon_fans(tris);
  ASSERT_EQ(faces.size(), 3u);
  EXPECT_EQ(faces[0], (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(faces[1], (std::vector<int>{4, 5, 6, 0}));  // same polygon, started at its 2nd corner
  EXPECT_EQ(faces[2], (std::vector<int>{6, 5, 7}));
}

TEST(GltfQuads, PairsOnlyFlatConvexConsecutiveTriangles) {
  Positions x(6, 3);
  x << 0, 0, 0,  1, 0, 0,  1, 1, 0,  0, 1, 0,  0.4, 0.4, 0,  2, 2, 2;
  // (0,1,2)+(0,2,3): a flat square → quad. (0,1,4)+(0,4,3): reflex at 4 → kept.
  auto quad = pair_consecutive_triangles({{0, 1, 2}, {0, 2, 3}}, x);
  ASSERT_EQ(quad.size(), 1u);
  EXPECT_EQ(quad[0].size(), 4u);
  EXPECT_EQ(pair_consecutive_triangles({{0, 1, 4}, {0, 4, 3}}, x).size(), 2u);
  // Folded by 90°: (0,1,2) and (0,2,5) with 5 far above the plane.
  x.row(5) << 0, 1, 1.4;
  EXPECT_EQ(pair_consecutive_triangles({{0, 1, 2}, {0, 2, 5}}, x).size(), 2u);
  // Not sharing an edge, or sharing it with the same orientation.
  EXPECT_EQ(pair_consecutive_triangles({{0, 1, 2}, {2, 3, 4}}, x).size(), 2u);
  EXPECT_EQ(pair_consecutive_triangles({{0, 1, 2}, {0, 1, 3}}, x).size(), 2u);
}

TEST(GltfQuads, BentPairsMergeOnlyWhenWrittenAsAFanSplit) {
  Positions x(4, 3);
  x << 0, 0, 0,  1, 0, 0,  1, 1, 0,  0, 1, 0;
  // Flat: any orientation of the shared diagonal 0–2 gives the quad.
  EXPECT_EQ(pair_consecutive_triangles({{0, 1, 2}, {2, 3, 0}}, x).size(), 1u);
  // Bent by 20° about the diagonal (vertex 3 lifted): the normals of (0,1,2) and (0,2,3) are
  // (0,0,1) and (h,−h,1), at atan(h√2) = 20°.
  x(3, 2) = std::tan(20.0 * M_PI / 180.0) / std::sqrt(2.0);
  EXPECT_EQ(pair_consecutive_triangles({{0, 1, 2}, {0, 2, 3}}, x).size(), 1u);  // Blender's split
  EXPECT_EQ(pair_consecutive_triangles({{2, 1, 0}, {3, 2, 0}}, x).size(), 1u);  // reversed
  // The same two triangles written any other way are two triangles of a curved triangle mesh.
  EXPECT_EQ(pair_consecutive_triangles({{0, 1, 2}, {2, 3, 0}}, x).size(), 2u);
  EXPECT_EQ(pair_consecutive_triangles({{1, 2, 0}, {3, 0, 2}}, x).size(), 2u);
}

// ---- constructed files: interleaved strides, quantized attributes, sparse targets ----

void put(std::vector<unsigned char>& data, const void* p, size_t n) {
  const auto* b = static_cast<const unsigned char*>(p);
  data.insert(data.end(), b, b + n);
}

std::string write_model(const tinygltf::Model& model, const std::string& path) {
  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  EXPECT_TRUE(writer.WriteGltfSceneToStream(&model, out, true, false));
  std::ofstream(path) << out.str();
  return path;
}

// Two triangles forming a unit square: positions interleaved with a normalized ushort
// attribute (stride 16), a sparse morph target moving vertex 2 only.
tinygltf::Model constructed_square() {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.buffers.emplace_back();
  auto& data = model.buffers[0].data;
  const float corners[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (int i = 0; i < 4; ++i) {
    put(data, corners[i], 12);
    const uint16_t uv[2] = {static_cast<uint16_t>(i * 20000), 65535};
    put(data, uv, 4);
  }
  const uint16_t indices[6] = {0, 1, 2, 0, 2, 3};
  put(data, indices, 12);
  const uint32_t sparse_index = 2;
  put(data, &sparse_index, 4);
  const float delta[3] = {0.5f, 0.25f, -1.0f};
  put(data, delta, 12);

  tinygltf::BufferView interleaved;
  interleaved.buffer = 0;
  interleaved.byteLength = 64;
  interleaved.byteStride = 16;
  tinygltf::BufferView index_view;
  index_view.buffer = 0;
  index_view.byteOffset = 64;
  index_view.byteLength = 12;
  tinygltf::BufferView sparse_indices = index_view, sparse_values = index_view;
  sparse_indices.byteOffset = 76;
  sparse_indices.byteLength = 4;
  sparse_values.byteOffset = 80;
  sparse_values.byteLength = 12;
  model.bufferViews = {interleaved, index_view, sparse_indices, sparse_values};

  tinygltf::Accessor position;
  position.bufferView = 0;
  position.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  position.type = TINYGLTF_TYPE_VEC3;
  position.count = 4;
  position.minValues = {0, 0, 0};
  position.maxValues = {1, 1, 0};
  tinygltf::Accessor uv = position;
  uv.byteOffset = 12;
  uv.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  uv.normalized = true;
  uv.type = TINYGLTF_TYPE_VEC2;
  uv.minValues.clear();
  uv.maxValues.clear();
  tinygltf::Accessor index;
  index.bufferView = 1;
  index.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  index.type = TINYGLTF_TYPE_SCALAR;
  index.count = 6;
  tinygltf::Accessor target = position;
  target.bufferView = -1;
  target.name = "lift";
  target.minValues = {0, 0, -1};  // of the deltas: 0 but at vertex 2
  target.maxValues = {0.5, 0.25, 0};
  target.sparse.isSparse = true;
  target.sparse.count = 1;
  target.sparse.indices.bufferView = 2;
  target.sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  target.sparse.values.bufferView = 3;
  target.sparse.indices.byteOffset = 0;  // tinygltf 2.7 leaves these uninitialised
  target.sparse.values.byteOffset = 0;
  model.accessors = {position, uv, index, target};

  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  prim.attributes = {{"POSITION", 0}, {"TEXCOORD_0", 1}};
  prim.indices = 2;
  prim.targets = {{{"POSITION", 3}}};
  tinygltf::Mesh mesh;
  mesh.primitives = {prim};
  model.meshes = {mesh};
  tinygltf::Node node;
  node.mesh = 0;
  node.translation = {5, 0, 0};  // the document is in world space
  model.nodes = {node};
  tinygltf::Scene scene;
  scene.nodes = {0};
  model.scenes = {scene};
  model.defaultScene = 0;
  return model;
}

TEST(GltfRead, InterleavedSparseAndNodeTransform) {
  const std::string dir = test::make_temp_dir("gltf-constructed");
  Document doc = load_document(write_model(constructed_square(), dir + "/square.gltf"));
  ASSERT_EQ(doc.num_vertices(), 4);
  EXPECT_EQ(doc.rest(2, 0), 6.0);  // mesh x = 1 moved by the node's translation
  EXPECT_EQ(doc.rest(2, 1), 1.0);
  EXPECT_EQ(doc.topology->num_quads(), 1);
  ASSERT_EQ(doc.sculpts.size(), 1u);
  EXPECT_EQ(doc.sculpts[0].name, "lift");  // accessor name
  Positions expected = doc.rest;
  expected.row(2) += Eigen::RowVector3d(0.5, 0.25, -1.0);
  EXPECT_TRUE(doc.sculpt_positions(0) == expected);

  // Sparse output reads back the same.
  SaveOptions sparse;
  sparse.sparse = true;
  save_document(doc, dir + "/sparse.glb", sparse);
  test::expect_valid_gltf(dir + "/sparse.glb");
  Document back = load_document(dir + "/sparse.glb");
  EXPECT_TRUE(back.gltf->model.accessors[back.gltf->model.meshes[0].primitives[0].targets[0].at("POSITION")]
                  .sparse.isSparse);
  EXPECT_TRUE(back.sculpt_positions(0) == expected);
}

// Two primitives (a strip and a fan) with their own POSITION accessors meet along x = 1. Each
// has a sparse target moving one vertex by the same delta: `fan_moves` = 3 moves the fan's
// (1,1,0), so both seam corners weld; 2 moves its (2,1,0), so (1,1,0) differs between the
// primitives and they would touch at the single point (1,0,0).
tinygltf::Model two_squares(uint32_t fan_moves) {
  tinygltf::Model model = constructed_square();
  auto& data = model.buffers[0].data;
  const size_t offset = data.size();
  const float corners[4][3] = {{1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}};
  put(data, corners, sizeof corners);
  put(data, &fan_moves, 4);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = offset;
  view.byteLength = sizeof corners;
  tinygltf::BufferView index_view = view;
  index_view.byteOffset = offset + sizeof corners;
  index_view.byteLength = 4;
  model.bufferViews.push_back(view);
  model.bufferViews.push_back(index_view);
  tinygltf::Accessor position = model.accessors[0];
  position.bufferView = static_cast<int>(model.bufferViews.size()) - 2;
  position.minValues = {1, 0, 0};
  position.maxValues = {2, 1, 0};
  model.accessors.push_back(position);
  tinygltf::Accessor target = model.accessors[3];
  target.sparse.indices.bufferView = static_cast<int>(model.bufferViews.size()) - 1;
  model.accessors.push_back(target);
  tinygltf::Primitive fan;
  fan.mode = TINYGLTF_MODE_TRIANGLE_FAN;  // non-indexed fan 0,1,2,3
  fan.attributes = {{"POSITION", static_cast<int>(model.accessors.size()) - 2}};
  fan.targets = {{{"POSITION", static_cast<int>(model.accessors.size()) - 1}}};
  model.meshes[0].primitives.push_back(fan);
  // First primitive as the strip 1,2,0,3 → triangles (1,2,0), (0,2,3): the same square.
  const uint16_t strip[4] = {1, 2, 0, 3};
  std::memcpy(&data[64], strip, 8);
  model.accessors[2].count = 4;
  model.meshes[0].primitives[0].mode = TINYGLTF_MODE_TRIANGLE_STRIP;
  return model;
}

TEST(GltfRead, StripAndFanPrimitivesWeldAcrossTheSeam) {
  const std::string dir = test::make_temp_dir("gltf-strip");
  Document doc = load_document(write_model(two_squares(3), dir + "/seam.gltf"));
  EXPECT_EQ(doc.gltf->file_vertex_count, 8);
  EXPECT_EQ(doc.num_vertices(), 6);
  EXPECT_EQ(doc.topology->num_quads(), 2);
  EXPECT_EQ(doc.topology->num_components(), 1);
  EXPECT_EQ(doc.topology->edges().size(), 7u);
  EXPECT_TRUE(doc.warnings.empty());
}

TEST(GltfRead, PartsTouchingAtOnePointStayApart) {
  const std::string dir = test::make_temp_dir("gltf-touch");
  Document doc = load_document(write_model(two_squares(2), dir + "/touch.gltf"));
  EXPECT_EQ(doc.num_vertices(), 8);  // (1,0,0) would join two fans: a non-manifold vertex
  EXPECT_EQ(doc.topology->num_components(), 2);
  EXPECT_TRUE(doc.topology->non_manifold_faces().empty());
  ASSERT_EQ(doc.warnings.size(), 1u);
  EXPECT_NE(doc.warnings[0].find("kept 1 groups of coincident vertices apart"), std::string::npos);
}

TEST(GltfWeld, UndoesWeldsThatBreakManifoldness) {
  // Two triangles (0,1,2) and (3,4,5) whose corners 0 and 3 coincide: a bow tie at one point.
  WeldMap bow_tie{{0, 1, 2, 0, 3, 4}, 5};
  EXPECT_EQ(undo_nonmanifold_welds(bow_tie, {{{0, 1, 2}}, {{3, 4, 5}}}), 1);
  EXPECT_EQ(bow_tie.welded, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  // Two copies of one triangle with the same orientation: the edges are used twice one way.
  WeldMap doubled{{0, 1, 2, 0, 1, 2}, 3};
  EXPECT_EQ(undo_nonmanifold_welds(doubled, {{{0, 1, 2}}, {{3, 4, 5}}}), 3);
  EXPECT_EQ(doubled.num_welded, 6);
  // A UV seam: quad split along its diagonal into copies 2/4 and 0/5 stays welded.
  WeldMap seam{{0, 1, 2, 3, 2, 0}, 4};
  EXPECT_EQ(undo_nonmanifold_welds(seam, {{{0, 1, 2}}, {{5, 4, 3}}}), 0);
  EXPECT_EQ(seam.num_welded, 4);
}

TEST(GltfWrite, SkippedLinePrimitivesGetMatchingZeroTargets) {
  tinygltf::Model model = constructed_square();
  tinygltf::Primitive outline;
  outline.mode = TINYGLTF_MODE_LINE_LOOP;
  outline.attributes = {{"POSITION", 0}};
  model.meshes[0].primitives.push_back(outline);
  const std::string dir = test::make_temp_dir("gltf-lines");
  Document doc = load_document(write_model(model, dir + "/lines.gltf"));
  ASSERT_EQ(doc.warnings.size(), 1u);
  EXPECT_NE(doc.warnings[0].find("skipped 1 point/line primitive"), std::string::npos);
  doc.add_sculpt("second", doc.rest * 2.0);
  save_document(doc, dir + "/out.glb");
  test::expect_valid_gltf(dir + "/out.glb");
  Document back = load_document(dir + "/out.glb");
  const auto& prims = back.gltf->model.meshes[0].primitives;
  ASSERT_EQ(prims.size(), 2u);
  EXPECT_EQ(prims[0].targets.size(), 2u);
  EXPECT_EQ(prims[1].targets.size(), 2u);
  EXPECT_EQ(prims[1].mode, TINYGLTF_MODE_LINE_LOOP);
  EXPECT_LT(max_difference(back.sculpt_positions(1), doc.rest * 2.0), 1e-6);
}

void expect_model_error(const tinygltf::Model& model, const std::string& fragment) {
  const std::string dir = test::make_temp_dir("gltf-bad");
  test::expect_load_error_at(write_model(model, dir + "/bad.gltf"), fragment);
}

TEST(GltfRead, MalformedConstructedFilesFailCleanly) {
  tinygltf::Model m = constructed_square();
  m.accessors[0].count = 1u << 30;
  expect_model_error(m, "invalid element count");
  m = constructed_square();
  m.accessors[0].count = 5;  // one more than the view holds
  expect_model_error(m, "needs 76 bytes");
  m = constructed_square();
  m.bufferViews[0].byteStride = 8;
  expect_model_error(m, "byteStride 8");
  m = constructed_square();
  m.accessors[3].sparse.count = 2;
  expect_model_error(m, "sparse");
  m = constructed_square();
  m.accessors[2].componentType = TINYGLTF_COMPONENT_TYPE_SHORT;
  expect_model_error(m, "index accessor");
  m = constructed_square();
  m.meshes[0].primitives[0].mode = TINYGLTF_MODE_LINE;
  expect_model_error(m, "only point/line primitives");
  m = constructed_square();
  m.nodes[0].children = {0};
  expect_model_error(m, "appears twice");
}

// The file is memory-mapped; an empty one has no mapping and is refused as empty (the message
// names the problem, not only a file whose name says it).
TEST(GltfRead, EmptyFileIsRefusedAsEmpty) {
  const std::string dir = test::make_temp_dir("gltf-blank");
  for (const std::string ext : {".glb", ".gltf"}) {
    const std::string path = dir + "/blank" + ext;
    std::ofstream{path};
    try {
      load_document(path);
      ADD_FAILURE() << ext << " loaded";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()), path + ": file is empty");
    }
  }
}

TEST(GltfRead, RefusesBufferOutsideTheFolder) {
  const std::string dir = test::make_temp_dir("gltf-escape");
  fs::create_directories(dir + "/inner");
  std::ofstream(dir + "/secret.bin", std::ios::binary) << std::string(92, '\0');
  std::ofstream(dir + "/inner/escape.gltf")
      << R"({"asset":{"version":"2.0"},"buffers":[{"uri":"../secret.bin","byteLength":92}]})";
  try {
    load_document(dir + "/inner/escape.gltf");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(e.problem().find("outside the file's folder"), std::string::npos) << e.what();
  }
}

// tinygltf joins an external buffer's uri to the folder of the path as given, so a relative path
// with folders in it (a .gltf + .bin pair as Blender's "glTF Separate" writes it) must resolve
// from the working directory, climbing out of it or not.
TEST(GltfRead, RelativePathsWithFoldersFindTheirExternalBuffers) {
  const std::string dir = test::make_temp_dir("gltf-relative");
  fs::create_directories(dir + "/chars/hero");
  fs::create_directories(dir + "/work/shot");
  std::ofstream(dir + "/chars/hero/hero.bin", std::ios::binary) << std::string(92, '\0');
  std::ofstream(dir + "/chars/hero/hero.gltf")
      << R"({"asset":{"version":"2.0"},"buffers":[{"uri":"hero.bin","byteLength":92}]})";
  const fs::path previous = fs::current_path();
  for (const auto& [cwd, path] : {std::pair{dir, std::string("chars/hero/hero.gltf")},
                                  std::pair{dir + "/work/shot", std::string("../../chars/hero/hero.gltf")}}) {
    fs::current_path(cwd);
    try {
      load_document(path);
      ADD_FAILURE() << "a glTF without meshes loaded";
    } catch (const Error& e) {
      // The buffer was found and read: what is left to refuse is the missing mesh.
      EXPECT_EQ(e.problem().find("outside the file's folder"), std::string::npos) << e.what();
      EXPECT_EQ(e.problem().find("not found"), std::string::npos) << e.what();
      EXPECT_NE(e.problem().find("mesh"), std::string::npos) << e.what();
    }
  }
  fs::current_path(previous);
}

TEST(GltfRead, MalformedAssimpFilesThrowNamingTheFile) {
  for (const std::string name :
       {"IndexOutOfRange/IndexOutOfRange.gltf", "IndexOutOfRange/AllIndicesOutOfRange.gltf",
        "MissingBin/BoxTextured.gltf", "BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb",
        "IncorrectVertexArrays/Cube.gltf", "RecursiveNodes/RecursiveNodes.gltf",
        "SchemaFailures/sceneWrongType.gltf"}) {
    SCOPED_TRACE(name);
    try {
      load_document(kAssimp + "/" + name);
      ADD_FAILURE();
    } catch (const Error& e) {
      EXPECT_EQ(e.where(), kAssimp + "/" + name);
      EXPECT_FALSE(e.problem().empty());
    }
  }
}

// ---- Blender round trips (driven by tests/scripts_blender.cmake; skipped in plain runs) ----

// (a) Blender built a 6×5 quad grid (Z-up, step 0.1) with shape keys Smile (z += x·y) and Frown
// (x += 0.5·y), flat-shaded every other face, and exported it; glTF axes are (x, z, −y).
TEST(Blender, ExportedQuadGridLoadsWithQuadsAndShapeKeys) {
  const char* path = std::getenv("SK_BLENDER_GRID");
  if (!path) GTEST_SKIP() << "needs the Blender export; run ctest -L blender";
  Document doc = load_document(path);
  EXPECT_EQ(doc.num_vertices(), 7 * 6);
  EXPECT_GT(doc.gltf->file_vertex_count, doc.num_vertices());  // flat faces were split
  EXPECT_EQ(doc.topology->num_quads(), 30);
  EXPECT_EQ(doc.topology->num_faces(), 30);
  EXPECT_EQ(doc.topology->num_boundary_loops(), 1);
  ASSERT_EQ(doc.sculpts.size(), 2u);
  EXPECT_EQ(doc.sculpts[0].name, "Smile");
  EXPECT_EQ(doc.sculpts[1].name, "Frown");
  const Positions smiles = doc.sculpt_positions(0), frowns = doc.sculpt_positions(1);
  for (int v = 0; v < doc.num_vertices(); ++v) {
    const double bx = doc.rest(v, 0), by = -doc.rest(v, 2);
    EXPECT_NEAR(doc.rest(v, 1), 0.0, 1e-7);
    const Eigen::RowVector3d smile = smiles.row(v) - doc.rest.row(v);
    const Eigen::RowVector3d frown = frowns.row(v) - doc.rest.row(v);
    EXPECT_LT((smile - Eigen::RowVector3d(0, bx * by, 0)).norm(), 1e-6) << v;
    EXPECT_LT((frown - Eigen::RowVector3d(0.5 * by, 0, 0)).norm(), 1e-6) << v;
  }
}

// (b) first half: sculptkit writes a quad grid with three sculpts as .glb (dense, normal deltas)
// and .gltf (sparse), and test (a)'s Blender export with an edited and an added sculpt, plus
// "<file>.expected" position lists that Blender checks after import.
TEST(Blender, WriteMorphTargetFilesForImport) {
  const char* dir = std::getenv("SK_BLENDER_OUT");
  if (!dir) GTEST_SKIP() << "writes files for the Blender import check; run ctest -L blender";
  Mesh grid = make_quad_grid(9, 7, 0.05);
  Document doc;
  doc.topology = grid.topology;
  doc.rest = grid.positions;
  Positions lift = doc.rest, twist = doc.rest, corner = doc.rest;
  for (int v = 0; v < doc.num_vertices(); ++v) {
    lift(v, 2) += 0.1 * std::sin(10 * doc.rest(v, 0));
    twist(v, 1) += 0.3 * doc.rest(v, 0) * doc.rest(v, 2) + 0.02 * doc.rest(v, 0);
  }
  corner.row(0) += Eigen::RowVector3d(0.01, 0.02, 0.03);  // one vertex: a real sparse target
  doc.add_sculpt("lift", lift);
  doc.add_sculpt("twist", twist);
  doc.add_sculpt("corner", corner);
  auto expected = [&](const std::string& path) {
    std::ostringstream out;
    out.precision(9);
    auto put_shape = [&](const std::string& name, const Positions& x) {
      for (int v = 0; v < x.rows(); ++v)
        out << name << ' ' << x(v, 0) << ' ' << x(v, 1) << ' ' << x(v, 2) << '\n';
    };
    put_shape("rest", doc.rest);
    for (const Sculpt& s : doc.sculpts) put_shape(s.name, s.shape.positions(doc.rest));
    write_file_atomic(path + ".expected", out.str());
  };
  SaveOptions dense;
  dense.normal_deltas = true;
  save_document(doc, std::string(dir) + "/dense.glb", dense);
  test::expect_valid_gltf(std::string(dir) + "/dense.glb");
  expected(std::string(dir) + "/dense.glb");
  SaveOptions sparse;
  sparse.sparse = true;
  save_document(doc, std::string(dir) + "/sparse.gltf", sparse);
  test::expect_valid_gltf(std::string(dir) + "/sparse.gltf");
  expected(std::string(dir) + "/sparse.gltf");
  // Our own reader agrees before Blender is asked.
  Document back = load_document(std::string(dir) + "/sparse.gltf");
  EXPECT_TRUE(back.topology->same_connectivity(*doc.topology));
  EXPECT_LT(max_difference(back.sculpt_positions(2), corner), 1e-7);

  // Blender's own export, edited: written in Blender's split layout (one primitive), so the
  // expected positions are listed per file vertex.
  const char* grid_path = std::getenv("SK_BLENDER_GRID");
  ASSERT_TRUE(grid_path) << "SK_BLENDER_GRID must name test (a)'s export";
  Document blender = load_document(grid_path);
  ASSERT_EQ(blender.gltf->primitives.size(), 1u);
  Positions smile = blender.sculpt_positions(0);
  smile = blender.rest + 2.0 * (smile - blender.rest);
  blender.set_sculpt_positions(0, smile);
  Positions raised = blender.rest;
  raised.col(1).array() += 0.05;
  blender.add_sculpt("Raise", raised);
  const std::string edited = std::string(dir) + "/edited.glb";
  save_document(blender, edited);
  test::expect_valid_gltf(edited);
  const auto& map = blender.gltf->primitives[0].to_document;
  std::ostringstream out;
  out.precision(9);
  auto put_shape = [&](const std::string& name, const Positions& x) {
    for (int v : map) out << name << ' ' << x(v, 0) << ' ' << x(v, 1) << ' ' << x(v, 2) << '\n';
  };
  put_shape("rest", blender.rest);
  for (const Sculpt& sculpt : blender.sculpts) put_shape(sculpt.name, sculpt.shape.positions(blender.rest));
  write_file_atomic(edited + ".expected", out.str());
}

}  // namespace
}  // namespace sk
