// Lossless write-back of glTF files (core/io/gltf/write.cpp): a written file differs from its
// input only where the user edited. Targets keep their index (new ones are appended), `weights`
// animations widen with the target list (CUBICSPLINE: three values per keyframe), unedited
// accessors keep their data and encoding, nothing is added that was not there (no `zfar: 0`, no
// null extras), unknown extensions stay, and a file edited ten times keeps its size. Files are
// compared as JSON with accessor data as numbers, and every written file goes through the
// Khronos glTF-Validator (tests/tools/gltf-validator).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/base/atomic_file.h"
#include "core/base/error.h"
#include "core/io/gltf/accessor.h"
#include "core/io/gltf/gltf.h"
#include "core/io/gltf/json_keep.h"
#include "core/io/gltf/source.h"
#include "core/io/io.h"
#include "tests/io/gltf/scene_fixture.h"
#include "tests/support/skinned_tube.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kAssimp = "/usr/share/assimp/models/glTF2";
const std::string kMorphCube = kAssimp + "/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf";

json file_json(const std::string& path) { return json::parse(split_gltf(read_file_bytes(path), path).json); }

// A float MAT4 accessor's values (skins' inverse bind matrices), which read_accessor leaves out.
std::vector<double> matrix_values(const tinygltf::Model& model, const tinygltf::Accessor& accessor) {
  const tinygltf::BufferView& view = model.bufferViews.at(accessor.bufferView);
  const size_t stride = view.byteStride ? view.byteStride : 64;
  const auto& data = model.buffers.at(view.buffer).data;
  std::vector<double> values;
  for (size_t i = 0; i < accessor.count; ++i)
    for (size_t c = 0; c < 16; ++c) {
      float v = 0;
      std::memcpy(&v, &data.at(view.byteOffset + accessor.byteOffset + i * stride + c * 4), 4);
      values.push_back(v);
    }
  return values;
}

// The file's JSON with accessor data as numbers: each accessor gains its values and loses where
// its bytes are; buffer views and buffers (the byte layout) are left out.
json as_numbers(const std::string& path) {
  json j = file_json(path);
  const Document doc = load_document(path);
  for (size_t a = 0; a < j["accessors"].size(); ++a) {
    json& accessor = j["accessors"][a];
    const tinygltf::Accessor& read = doc.gltf->model.accessors[a];
    const bool matrix = read.type == TINYGLTF_TYPE_MAT4 && read.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
    accessor["values"] = matrix ? matrix_values(doc.gltf->model, read)
                                : read_accessor(doc.gltf->model, static_cast<int>(a), path).values;
    accessor.erase("bufferView");
    accessor.erase("byteOffset");
    if (accessor.contains("sparse")) accessor["sparse"] = accessor["sparse"]["count"];
  }
  j.erase("bufferViews");
  j.erase("buffers");
  return j;
}

// JSON-pointer paths where `out` differs from `in`.
std::vector<std::string> changed_paths(const json& in, const json& out) {
  std::vector<std::string> paths;
  for (const json& op : json::diff(in, out)) paths.push_back(op["path"].get<std::string>());
  return paths;
}

// Every changed path starts with one of `allowed`.
void expect_changes_only_in(const json& in, const json& out, const std::vector<std::string>& allowed) {
  for (const std::string& path : changed_paths(in, out)) {
    const bool ok = std::any_of(allowed.begin(), allowed.end(), [&](const std::string& prefix) {
      return path.rfind(prefix, 0) == 0 && (path.size() == prefix.size() || path[prefix.size()] == '/');
    });
    EXPECT_TRUE(ok) << "changed outside the edit: " << path;
  }
}

std::vector<std::string> target_names(const Document& doc) {
  std::vector<std::string> names;
  for (const Sculpt& s : doc.sculpts) names.push_back(s.name);
  return names;
}

std::string accessor_path(int a) { return "/accessors/" + std::to_string(a); }

// The validator's comparison with the input can fail: a written file is not blamed for the
// input's own errors, but each error the input lacks, or has fewer times, is reported.
TEST(GltfValidator, ReportsWhatTheWrittenFileAddsToTheInput) {
  const std::string dir = test::make_temp_dir("validator_compare");
  const std::string valid = test::write_skinned_tube(dir, "tube");
  test::expect_valid_gltf(valid);  // the skinned fixture itself, without an input to excuse it
  const std::string written = dir + "/written.gltf";
  save_document(load_document(valid), written);
  test::expect_valid_gltf(written, valid);

  json broken = file_json(written);  // a copy whose target lacks the min glTF requires
  broken["accessors"][broken["meshes"][0]["primitives"][0]["targets"][0]["POSITION"].get<int>()].erase("min");
  const test::CommandResult r = test::validate_gltf(test::write_file(dir + "/broken.gltf", broken.dump()), valid);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(test::count_lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("MESH_PRIMITIVE_POSITION_ACCESSOR_WITHOUT_BOUNDS /meshes/0/primitives/0/targets/0/POSITION"),
            std::string::npos) << r.out;

  // An input with a joint repeated over JOINTS_0/JOINTS_1: written back, its errors are its own.
  test::SkinnedTube repeated;
  repeated.repeated_joint = true;
  const std::string invalid = test::write_skinned_tube(dir, "repeated", repeated);
  const std::string from_invalid = dir + "/from_repeated.gltf";
  save_document(load_document(invalid), from_invalid);
  EXPECT_EQ(test::validate_gltf(from_invalid).exit_code, 1);
  test::expect_valid_gltf(from_invalid, invalid);
  // The same error at more vertices (a wider blend) than the input has is reported.
  repeated.blend = 0.6;
  const test::CommandResult more = test::validate_gltf(test::write_skinned_tube(dir, "wider", repeated), invalid);
  EXPECT_EQ(more.exit_code, 1);
  EXPECT_NE(more.out.find("ACCESSOR_JOINTS_INDEX_DUPLICATE /meshes/0/primitives/0/attributes/JOINTS_0"),
            std::string::npos) << more.out;
}

// The Khronos AnimatedMorphCube ("thin", "angle", a LINEAR weights animation) gains "puff".
TEST(GltfWriteBack, MorphCubeGainsATargetAtTheEndAndItsWeightAnimationWidens) {
  const std::string dir = test::make_temp_dir("gltf-back-morphcube");
  Document doc = load_document(kMorphCube);
  Positions puff = doc.rest;
  puff.row(0) *= 1.25;
  doc.sculpts.insert(doc.sculpts.begin(), {"puff", SculptShape(doc.rest, puff)});  // first in the document, last in the file
  for (const std::string ext : {".gltf", ".glb"}) {
    SCOPED_TRACE(ext);
    const std::string out = dir + "/cube" + ext;
    save_document(doc, out);
    test::expect_valid_gltf(out, kMorphCube);
    const Document back = load_document(out);
    EXPECT_EQ(target_names(back), (std::vector<std::string>{"thin", "angle", "puff"}));
    EXPECT_LT((back.sculpt_positions(2) - puff).cwiseAbs().maxCoeff(), 1e-6);

    const json in = as_numbers(kMorphCube), written = as_numbers(out);
    const auto& sampler = doc.gltf->model.animations[0].samplers[0];
    // Appended elements ("-" in a JSON patch): the new target, its weight, its accessors.
    expect_changes_only_in(in, written, {"/meshes/0/primitives/0/targets/-", "/meshes/0/weights/-", "/accessors/-",
                                         accessor_path(sampler.output)});
    EXPECT_EQ(written["accessors"].size(), in["accessors"].size() + 1);
    EXPECT_EQ(written["meshes"][0]["weights"], (json{0.0, 0.0, 0.0}));
    // Per keyframe, the two values it had and a zero for the new target.
    const std::vector<double> before = in["accessors"][sampler.output]["values"];
    const std::vector<double> after = written["accessors"][sampler.output]["values"];
    ASSERT_EQ(after.size(), before.size() / 2 * 3);
    for (size_t key = 0; key < before.size() / 2; ++key) {
      EXPECT_EQ(after[3 * key], before[2 * key]);
      EXPECT_EQ(after[3 * key + 1], before[2 * key + 1]);
      EXPECT_EQ(after[3 * key + 2], 0.0);
    }
    EXPECT_EQ(written["accessors"][sampler.output]["count"], after.size());
  }
}

// Adds to the character's body node a CUBICSPLINE weights animation of two keyframes.
void add_cubic_weights_animation(test::SceneBuilder& b) {
  const std::vector<float> times = {0.0f, 1.0f};
  // Per keyframe: in-tangents (smile, frown), values, out-tangents.
  const std::vector<float> values = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f, 0.8f, 0.9f, 1.0f, 1.1f, 1.2f};
  const auto scalar = [&](const std::vector<float>& v, bool bounds) {
    tinygltf::Accessor a;
    a.bufferView = b.add_data(v.data(), v.size() * 4);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = TINYGLTF_TYPE_SCALAR;
    a.count = v.size();
    if (bounds) a.minValues = {v.front()}, a.maxValues = {v.back()};
    b.model.accessors.push_back(a);
    return static_cast<int>(b.model.accessors.size()) - 1;
  };
  tinygltf::Animation animation;
  tinygltf::AnimationSampler sampler;
  sampler.input = scalar(times, true);
  sampler.output = scalar(values, false);
  sampler.interpolation = "CUBICSPLINE";
  animation.samplers.push_back(sampler);
  tinygltf::AnimationChannel channel;
  channel.sampler = 0;
  channel.target_node = 0;
  channel.target_path = "weights";
  animation.channels.push_back(channel);
  b.model.animations.push_back(animation);
}

Positions part_moved(const Document& doc, const std::string& node, double dz) {
  Positions x = doc.rest;
  for (const GltfPartInfo& part : gltf_parts(doc))
    if (part.node == node) x.middleRows(part.first_vertex, part.vertex_count).col(2).array() += dz;
  return x;
}

TEST(GltfWriteBack, CubicSplineWeightsGetAZeroPerTangentAndValue) {
  const std::string dir = test::make_temp_dir("gltf-back-cubic");
  test::SceneBuilder scene = test::character_scene();
  add_cubic_weights_animation(scene);
  const std::string input = scene.write(dir + "/cubic.gltf");
  Document doc = load_document(input);
  doc.add_sculpt("grow", part_moved(doc, "BodyNode", 0.5));
  const std::string out = dir + "/out.gltf";
  save_document(doc, out);
  const json written = as_numbers(out);
  const int output = doc.gltf->model.animations[0].samplers[0].output;
  EXPECT_EQ(written["accessors"][output]["values"],
            (json{0.1f, 0.2f, 0.0, 0.3f, 0.4f, 0.0, 0.5f, 0.6f, 0.0, 0.7f, 0.8f, 0.0, 0.9f, 1.0f, 0.0, 1.1f, 1.2f, 0.0}));
  EXPECT_EQ(written["accessors"][output]["count"], 18);
  const Document back = load_document(out);
  EXPECT_EQ(gltf_meshes_with_sculpt(back, back.find_sculpt("grow")), std::vector<std::string>{"Body"});
}

// The character with what the write used to lose: a perspective camera without zfar (infinite),
// a vendor extension on a node, an unknown member on the asset.
std::string studio_file(const std::string& dir) {
  const std::string path = test::character_scene().write(dir + "/studio.gltf");
  json j = file_json(path);
  j["cameras"] = json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.01}}}}});
  j["nodes"].push_back({{"name", "Camera"}, {"camera", 0}, {"extensions", {{"VENDOR_rig_meta", {{"id", 7}}}}}});
  j["scenes"][0]["nodes"].push_back(j["nodes"].size() - 1);
  j["extensionsUsed"] = json::array({"VENDOR_rig_meta"});
  return test::write_file(path, j.dump(2));
}

// Ten rounds of one edit (the body's smile): the size stays the first round's, the JSON outside the
// smile's accessor is the input's, no default field appears, the vendor extension stays.
TEST(GltfWriteBack, TenEditsKeepTheSizeAndTheJsonOutsideTheEdit) {
  const std::string dir = test::make_temp_dir("gltf-back-ten");
  const std::string input = studio_file(dir);
  const json in = as_numbers(input);
  const int smile = file_json(input)["meshes"][0]["primitives"][0]["targets"][0]["POSITION"];
  for (const std::string ext : {".gltf", ".glb"}) {
    SCOPED_TRACE(ext);
    std::string previous = input;
    uintmax_t first_size = 0;
    for (int round = 1; round <= 10; ++round) {
      Document doc = load_document(previous);
      test::edit_sculpt(doc, doc.find_sculpt("smile"), [&](Positions& x) {
        x.row(round % 3).array() += 0.01 * round;  // a body vertex (the body's are the first)
      });
      const std::string out = dir + "/round" + std::to_string(round) + ext;
      save_document(doc, out);
      if (round == 1) first_size = fs::file_size(out);
      // Only the edited accessor's min/max change length as text (a few digits each).
      EXPECT_LE(std::max(fs::file_size(out), first_size) - std::min(fs::file_size(out), first_size), 64u) << out;
      expect_changes_only_in(in, as_numbers(out), {accessor_path(smile) + "/values", accessor_path(smile) + "/min",
                                                   accessor_path(smile) + "/max"});
      test::expect_valid_gltf(out, input);
      previous = out;
    }
    const json last = file_json(previous);
    EXPECT_FALSE(last["cameras"][0]["perspective"].contains("zfar"));
    EXPECT_FALSE(last["meshes"][2].contains("extras"));  // the hat has no targets
    EXPECT_EQ(last["nodes"][4]["extensions"], (json{{"VENDOR_rig_meta", {{"id", 7}}}}));
  }
  // The .gltf rounds carry the input's bytes plus base64 only: no accessor was added.
  EXPECT_EQ(file_json(dir + "/round10.gltf")["accessors"].size(), in["accessors"].size());
}

// A target written sparse stays sparse when edited without the sparse option; a dense one
// stays dense, in its own bytes.
TEST(GltfWriteBack, SparseTargetsStaySparseAndDenseStayDense) {
  const std::string dir = test::make_temp_dir("gltf-back-sparse");
  Document doc = load_document(test::character_scene().write(dir + "/in.gltf"));
  doc.add_sculpt("lift", part_moved(doc, "HatNode", 0.25));
  SaveOptions sparse;
  sparse.sparse = true;
  const std::string first = dir + "/sparse.gltf";
  save_document(doc, first, sparse);
  const json in = file_json(first);
  const auto accessor_of = [](const json& j, int mesh, int target) {
    return j["accessors"][j["meshes"][mesh]["primitives"][0]["targets"][target]["POSITION"].get<int>()];
  };
  ASSERT_TRUE(accessor_of(in, 0, 1).contains("sparse"));  // frown moves one corner of eight
  ASSERT_FALSE(accessor_of(in, 0, 0).contains("sparse"));  // smile moves half of them

  Document again = load_document(first);
  Positions frown = again.sculpt_positions(again.find_sculpt("frown"));
  Positions smile = again.sculpt_positions(again.find_sculpt("smile"));
  for (const GltfPartInfo& part : gltf_parts(again))
    if (part.node == "BodyNode") frown(part.first_vertex + 1, 0) += 0.1, smile(part.first_vertex, 1) -= 0.1;
  again.set_sculpt_positions(again.find_sculpt("frown"), frown);
  again.set_sculpt_positions(again.find_sculpt("smile"), smile);
  const std::string second = dir + "/edited.gltf";
  save_document(again, second);
  test::expect_valid_gltf(second, first);
  const json out = file_json(second);
  EXPECT_EQ(accessor_of(out, 0, 1)["sparse"]["count"], 2);
  EXPECT_FALSE(accessor_of(out, 0, 0).contains("sparse"));
  EXPECT_EQ(accessor_of(out, 0, 0)["bufferView"], accessor_of(in, 0, 0)["bufferView"]);
  const Document back = load_document(second);
  EXPECT_LT((back.sculpt_positions(back.find_sculpt("frown")) - frown).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((back.sculpt_positions(back.find_sculpt("smile")) - smile).cwiseAbs().maxCoeff(), 1e-6);
}

// Both eyes of the character (one mesh "Eye", nodes EyeL and EyeR) blink differently.
Document eyes_blinking_differently(const std::string& input) {
  Document doc = load_document(input);
  test::edit_sculpt(doc, doc.find_sculpt("blink"), [&](Positions& blink) {
    for (const GltfPartInfo& part : gltf_parts(doc)) {
      if (part.node == "EyeL") blink.middleRows(part.first_vertex, part.vertex_count).col(1).array() += 0.02;
      if (part.node == "EyeR") blink.middleRows(part.first_vertex, part.vertex_count).col(0).array() += 0.01;
    }
  });
  return doc;
}

TEST(GltfWriteBack, InstancesEditedDifferentlyAreRefusedNamingMeshNodesAndShape) {
  const std::string dir = test::make_temp_dir("gltf-back-refuse");
  const Document doc = eyes_blinking_differently(test::character_scene().write(dir + "/in.gltf"));
  SaveOptions refuse;
  refuse.instances = GltfInstances::refuse;
  const std::string out = dir + "/out.glb";
  try {
    save_document(doc, out, refuse);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where(), out);
    const std::string line = e.problem();
    for (const char* name : {"mesh 'Eye'", "'EyeL'", "'EyeR'", "'blink'", "--instances split"})
      EXPECT_NE(line.find(name), std::string::npos) << line;
    EXPECT_EQ(line.find('\n'), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(out));
}

// The refusal carries what a front end names when it asks whether to split (app/ui/split_prompt).
TEST(GltfWriteBack, TheInstancesRefusalCarriesTheMeshTheNodesAndTheShape) {
  const std::string dir = test::make_temp_dir("gltf-back-refuse-fields");
  const Document doc = eyes_blinking_differently(test::character_scene().write(dir + "/in.gltf"));
  SaveOptions refuse;
  refuse.instances = GltfInstances::refuse;
  try {
    save_document(doc, dir + "/out.gltf", refuse);
    ADD_FAILURE() << "no error";
  } catch (const InstanceConflictError& e) {
    EXPECT_EQ(e.mesh, "Eye");
    EXPECT_EQ(e.nodes, (std::vector<std::string>{"'EyeL'", "'EyeR'"}));
    EXPECT_EQ(e.shape, "blink");
  }
}

TEST(GltfWriteBack, SplitInstancesGetAMeshOfTheirOwnAndKeepTheirEdits) {
  const std::string dir = test::make_temp_dir("gltf-back-split");
  const std::string input = test::character_scene().write(dir + "/in.gltf");
  const Document doc = eyes_blinking_differently(input);
  SaveOptions split;
  split.instances = GltfInstances::split;
  const std::string out = dir + "/out.gltf";
  EXPECT_TRUE(save_document(doc, out, split).empty());
  test::expect_valid_gltf(out, input);
  const Document back = load_document(out);
  const int blink = doc.find_sculpt("blink");
  EXPECT_LT((back.sculpt_positions(back.find_sculpt("blink")) - doc.sculpt_positions(blink)).cwiseAbs().maxCoeff(), 1e-6);
  const json in = as_numbers(input), written = as_numbers(out);
  ASSERT_EQ(written["meshes"].size(), in["meshes"].size() + 1);
  EXPECT_EQ(written["meshes"].back()["name"], "Eye.EyeR");
  EXPECT_EQ(written["nodes"][2]["mesh"], in["meshes"].size());  // EyeR shows the new mesh
  EXPECT_EQ(written["nodes"][1]["mesh"], 1);                     // EyeL keeps "Eye"
  const int eye_blink = in["meshes"][1]["primitives"][0]["targets"][0]["POSITION"];
  expect_changes_only_in(in, written, {"/meshes/-", "/nodes/2/mesh", "/accessors/-", accessor_path(eye_blink)});
}

// The CLI: a painted selection (bandage) that edits the two eyes differently is refused in one
// line unless --instances split; `--select all` takes the first instance with one warning.
TEST(GltfWriteBack, CliPaintedSelectionOnTwoInstancesIsRefusedUnlessSplit) {
  const std::string dir = test::make_temp_dir("gltf-back-cli-instances");
  const std::string input = test::character_scene().write(dir + "/in.gltf");
  const Document doc = load_document(input);
  std::string selection;
  for (const GltfPartInfo& part : gltf_parts(doc)) {
    if (part.node == "EyeL") selection += std::to_string(part.first_vertex + 7) + "\n";
    if (part.node == "EyeR") selection += std::to_string(part.first_vertex + 6) + "\n";
  }
  const std::string select = "file:" + test::write_file(dir + "/eyes.txt", selection);
  const std::string base = "bandage --mesh " + test::quoted(input) + " --select " + test::quoted(select) + " -o ";
  const std::string refused = dir + "/refused.glb";
  const test::CommandResult r = test::run_cli(base + test::quoted(refused));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(test::count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("mesh 'Eye' is shared by 'EyeL' and 'EyeR'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'basis'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(refused));

  const std::string split = dir + "/split.glb";
  const test::CommandResult s = test::run_cli(base + test::quoted(split) + " --instances split");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  test::expect_valid_gltf(split, input);
  EXPECT_EQ(file_json(split)["meshes"].size(), file_json(input)["meshes"].size() + 1);
}

TEST(GltfWriteBack, UnreadableRequiredExtensionIsRefusedNamingIt) {
  const std::string dir = test::make_temp_dir("gltf-back-required");
  const std::string path = test::character_scene().write(dir + "/in.gltf");
  json j = file_json(path);
  j["extensionsUsed"] = j["extensionsRequired"] = json::array({"KHR_accessor_float64"});
  test::expect_load_error_at(test::write_file(path, j.dump()), "KHR_accessor_float64");
}

// The Khronos 2CylinderEngine in its Draco form reads as its uncompressed GLB (within Draco's
// quantization) and is written back uncompressed: no Draco extension left, validator clean.
TEST(GltfWriteBack, DracoInputIsDecodedAndWrittenBackUncompressed) {
  const std::string input = kAssimp + "/draco/2CylinderEngine.gltf";
  Document doc = load_document(input);
  const Document plain = load_document(kAssimp + "/2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
  ASSERT_EQ(gltf_parts(doc).size(), gltf_parts(plain).size());
  const double diagonal = (plain.rest.colwise().maxCoeff() - plain.rest.colwise().minCoeff()).norm();
  EXPECT_LT((doc.rest.colwise().maxCoeff() - plain.rest.colwise().maxCoeff()).cwiseAbs().maxCoeff(), 1e-3 * diagonal);
  EXPECT_LT((doc.rest.colwise().minCoeff() - plain.rest.colwise().minCoeff()).cwiseAbs().maxCoeff(), 1e-3 * diagonal);
  EXPECT_EQ(doc.topology->num_faces() > 0, true);

  const GltfPartInfo first = gltf_parts(doc)[0];
  Positions lift = doc.rest;
  lift.middleRows(first.first_vertex, first.vertex_count).col(2).array() += 1.0;
  doc.add_sculpt("lift", lift);
  const std::string dir = test::make_temp_dir("gltf-back-draco");
  const std::string out = dir + "/engine.glb";
  save_document(doc, out);
  test::expect_valid_gltf(out, input);
  const json written = file_json(out);
  EXPECT_FALSE(written.contains("extensionsRequired"));
  EXPECT_FALSE(written.contains("extensionsUsed"));
  for (const json& mesh : written["meshes"])
    for (const json& prim : mesh["primitives"]) EXPECT_FALSE(prim.contains("extensions"));
  const Document back = load_document(out);
  EXPECT_LT((back.rest - doc.rest).cwiseAbs().maxCoeff(), 1e-9 * diagonal);
  const Positions lifted = back.sculpt_positions(back.find_sculpt("lift"));  // other instances of its mesh follow
  EXPECT_LT((lifted.middleRows(first.first_vertex, first.vertex_count) -
             lift.middleRows(first.first_vertex, first.vertex_count)).cwiseAbs().maxCoeff(), 1e-6 * diagonal);
  // The compressed streams left with the compression: the file holds the decoded data only.
  EXPECT_LT(fs::file_size(out), 2 * fs::file_size(kAssimp + "/2CylinderEngine-glTF-Binary/2CylinderEngine.glb"));
}

// glTF-Transform's tool (tests/tools/gltf-validator) run on `in`, writing `out`.
void gltf_transform(const std::string& command, const std::string& in, const std::string& out) {
  const std::string tool = test::source_dir() + "/tests/tools/gltf-validator/node_modules/.bin/gltf-transform";
  const test::CommandResult made =
      test::run_shell(test::quoted(tool) + " " + command + " " + test::quoted(in) + " " + test::quoted(out));
  ASSERT_EQ(made.exit_code, 0) << made.out << made.err;
}

// The AnimatedMorphCube compressed by glTF-Transform (EXT_meshopt_compression: geometry, targets
// and the weights animation, quantized first) reads as the original within that quantization and
// is written back uncompressed: the extension leaves the file, the JSON outside the edited target
// and the extension lists stays as the compressed file had it, validator clean.
TEST(GltfWriteBack, MeshoptInputIsDecodedAndWrittenBackUncompressed) {
  const std::string dir = test::make_temp_dir("gltf-back-meshopt");
  const std::string input = dir + "/cube.glb";
  gltf_transform("meshopt", kMorphCube, input);
  const json raw = file_json(input);
  ASSERT_NE(raw["extensionsRequired"], json());
  ASSERT_NE(std::find(raw["extensionsRequired"].begin(), raw["extensionsRequired"].end(), "EXT_meshopt_compression"),
            raw["extensionsRequired"].end());
  Document doc = load_document(input);
  const Document plain = load_document(kMorphCube);
  ASSERT_EQ(doc.rest.rows(), plain.rest.rows());
  ASSERT_EQ(doc.sculpts.size(), plain.sculpts.size());  // the tool drops accessor names, so not the target names
  // The tool reorders vertices: each decoded vertex (rest and every target position) lies within
  // the quantization (14-bit positions over the mesh's box, its default; targets no coarser) of
  // an original one.
  const double step = (plain.rest.colwise().maxCoeff() - plain.rest.colwise().minCoeff()).maxCoeff() / (1 << 13);
  const auto stacked = [](const Document& d) {
    Eigen::MatrixXd all(d.rest.rows(), 3 * (1 + d.sculpts.size()));
    all.leftCols(3) = d.rest;
    for (size_t t = 0; t < d.sculpts.size(); ++t) all.middleCols(3 * (t + 1), 3) = d.sculpt_positions(t);
    return all;
  };
  const Eigen::MatrixXd decoded = stacked(doc), original = stacked(plain);
  for (Eigen::Index v = 0; v < decoded.rows(); ++v) {
    double nearest = INFINITY;
    for (Eigen::Index w = 0; w < original.rows(); ++w)
      nearest = std::min(nearest, (decoded.row(v) - original.row(w)).cwiseAbs().maxCoeff());
    EXPECT_LT(nearest, 2 * step) << "vertex " << v;
  }
  EXPECT_EQ(doc.topology->num_faces(), plain.topology->num_faces());

  test::edit_sculpt(doc, 0, [&](Positions& p) { p.row(0).array() += 0.1; });
  const std::string out = dir + "/out.glb";
  save_document(doc, out);
  test::expect_valid_gltf(out, kMorphCube);
  const json written_raw = file_json(out);
  EXPECT_FALSE(written_raw.dump().find("EXT_meshopt_compression") != std::string::npos);
  const json in = as_numbers(input), written = as_numbers(out);
  const int edited = raw["meshes"][0]["primitives"][0]["targets"][0]["POSITION"];
  expect_changes_only_in(in, written, {accessor_path(edited), "/extensionsUsed", "/extensionsRequired"});
  EXPECT_EQ(written["animations"], in["animations"]);
  const Document back = load_document(out);
  EXPECT_LT((back.rest - doc.rest).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((back.sculpt_positions(0) - doc.sculpt_positions(0)).cwiseAbs().maxCoeff(), 1e-6);
}

// The skinned simple_skin compressed by glTF-Transform: its rotation track (QUATERNION filter)
// reads as the original within the filter's precision, and the file is written back uncompressed.
TEST(GltfWriteBack, MeshoptRotationTrackIsDecoded) {
  const std::string dir = test::make_temp_dir("gltf-back-meshopt-skin");
  const std::string plain_path = kAssimp + "/simple_skin/simple_skin.gltf";
  const std::string input = dir + "/skin.glb";
  gltf_transform("meshopt", plain_path, input);
  Document doc = load_document(input);
  const Document plain = load_document(plain_path);
  const auto rotations = [](const Document& d, const std::string& where) {
    return read_accessor(d.gltf->model, d.gltf->model.animations.at(0).samplers.at(0).output, where);
  };
  const AccessorValues decoded = rotations(doc, input), original = rotations(plain, plain_path);
  ASSERT_EQ(decoded.count, original.count);
  ASSERT_EQ(decoded.components, 4);
  for (int k = 0; k < decoded.count; ++k) {
    double same = 0, flipped = 0;  // q and -q are the same rotation
    for (int c = 0; c < 4; ++c) {
      same = std::max(same, std::abs(decoded.values[4 * k + c] - original.values[4 * k + c]));
      flipped = std::max(flipped, std::abs(decoded.values[4 * k + c] + original.values[4 * k + c]));
    }
    EXPECT_LT(std::min(same, flipped), 1e-3) << "keyframe " << k;
  }
  doc.add_sculpt("bulge", doc.rest * 1.1);
  const std::string out = dir + "/out.glb";
  save_document(doc, out);
  test::expect_valid_gltf(out, plain_path);
  EXPECT_EQ(file_json(out).dump().find("EXT_meshopt_compression"), std::string::npos);
  const AccessorValues back = rotations(load_document(out), out);
  EXPECT_EQ(back.values, decoded.values);
}

// A compressed view whose stream is cut short is refused in one line naming the view.
TEST(GltfWriteBack, TruncatedMeshoptStreamIsRefused) {
  const std::string dir = test::make_temp_dir("gltf-back-meshopt-bad");
  const std::string input = dir + "/cube.glb";
  gltf_transform("meshopt", kMorphCube, input);
  const std::string bytes = read_file_bytes(input);
  const GltfChunks chunks = split_gltf(bytes, input);
  json j = json::parse(chunks.json);
  size_t view = 0;
  while (view < j["bufferViews"].size() && !j["bufferViews"][view].contains("extensions")) ++view;
  ASSERT_LT(view, j["bufferViews"].size());
  j["bufferViews"][view]["extensions"]["EXT_meshopt_compression"]["byteLength"] = 4;
  test::expect_load_error_at(test::write_file(dir + "/bad.glb", join_glb(j.dump(), chunks.binary)),
                             "buffer view " + std::to_string(view) + ": EXT_meshopt_compression data does not decode");
}

// A .glb's binary chunk is written from the written model's buffer, apart from its JSON: it holds
// the buffer the .gltf write of the same document embeds, and its JSON is that write's but for the
// buffer's URI (an embedded image, extras, an added target).
TEST(GltfWriteBack, GlbChunksAreTheGltfWritesBufferAndJson) {
  const std::string dir = test::make_temp_dir("gltf-back-glb-pieces");
  const std::string box = kAssimp + "/BoxTextured-glTF-Binary/BoxTextured.glb";
  const std::string box_bytes = read_file_bytes(box);
  const GltfChunks chunks = split_gltf(box_bytes, box);
  json j = json::parse(chunks.json);
  j["asset"]["extras"] = {{"note", "kept"}};
  j["nodes"][0]["extras"] = {{"weight", 1.5}};
  Document doc = load_document(test::write_file(dir + "/box.glb", join_glb(j.dump(), chunks.binary)));
  Positions lifted = doc.rest;
  lifted(0, 1) += 0.25;
  doc.add_sculpt("lift", lifted);
  save_document(doc, dir + "/out.glb");
  save_document(doc, dir + "/out.gltf");
  const std::string glb = read_file_bytes(dir + "/out.glb");
  const GltfChunks written = split_gltf(glb, dir + "/out.glb");
  json glb_json = json::parse(written.json), gltf_json = json::parse(read_file_bytes(dir + "/out.gltf"));
  const Document text = load_document(dir + "/out.gltf");
  const std::vector<unsigned char>& embedded = text.gltf->model.buffers.at(0).data;
  const size_t length = glb_json["buffers"][0]["byteLength"].get<size_t>();
  ASSERT_EQ(length, embedded.size());
  ASSERT_EQ(written.binary.size(), (length + 3) / 4 * 4);
  EXPECT_TRUE(written.binary.substr(0, length) == std::string(embedded.begin(), embedded.end()));
  EXPECT_EQ(std::string(written.binary.substr(length)), std::string(written.binary.size() - length, '\0'));
  for (json& buffer : gltf_json["buffers"]) buffer.erase("uri");
  EXPECT_EQ(glb_json, gltf_json);
  EXPECT_EQ(glb_json["asset"]["extras"]["note"], "kept");
  EXPECT_EQ(glb_json["images"][0]["mimeType"], "image/png");
  uint32_t total = 0;
  std::memcpy(&total, glb.data() + 8, 4);
  EXPECT_EQ(total, glb.size());
}

// The body of the character with two UV sets and vertex colours: they come back as they were
// when a target is edited and one is added.
TEST(GltfWriteBack, TwoUvSetsAndVertexColoursStay) {
  const std::string dir = test::make_temp_dir("gltf-back-uvs");
  test::SceneBuilder scene = test::character_scene();
  const auto add = [&](const std::vector<float>& values, int type) {
    tinygltf::Accessor a;
    a.bufferView = scene.add_data(values.data(), values.size() * 4);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = type;
    a.count = values.size() / tinygltf::GetNumComponentsInType(type);
    scene.model.accessors.push_back(a);
    return static_cast<int>(scene.model.accessors.size()) - 1;
  };
  std::vector<float> uv0, uv1, colour;
  for (int v = 0; v < 8; ++v) {
    uv0.insert(uv0.end(), {0.125f * v, 1.0f - 0.125f * v});
    uv1.insert(uv1.end(), {0.5f, 0.0625f * v});
    colour.insert(colour.end(), {1.0f, 0.125f * v, 0.0f, 1.0f});
  }
  auto& body = scene.model.meshes[0].primitives[0].attributes;
  body["TEXCOORD_0"] = add(uv0, TINYGLTF_TYPE_VEC2);
  body["TEXCOORD_1"] = add(uv1, TINYGLTF_TYPE_VEC2);
  body["COLOR_0"] = add(colour, TINYGLTF_TYPE_VEC4);
  const std::string input = scene.write(dir + "/uvs.gltf");
  Document doc = load_document(input);
  test::edit_sculpt(doc, doc.find_sculpt("smile"), [&](Positions& p) { p.row(1).array() += 0.02; });  // a body vertex
  doc.add_sculpt("grow", part_moved(doc, "BodyNode", 0.1));
  const std::string out = dir + "/out.glb";
  save_document(doc, out);
  test::expect_valid_gltf(out, input);
  const json in = as_numbers(input), written = as_numbers(out);
  const int smile = file_json(input)["meshes"][0]["primitives"][0]["targets"][0]["POSITION"];
  expect_changes_only_in(in, written, {accessor_path(smile), "/accessors/-", "/meshes/0/primitives/0/targets/-",
                                       "/meshes/0/weights/-", "/meshes/0/extras/targetNames/-"});
  EXPECT_EQ(written["meshes"][0]["primitives"][0]["attributes"], in["meshes"][0]["primitives"][0]["attributes"]);
}

// A file quantized by glTF-Transform (KHR_mesh_quantization): the edited target is written as
// float at its own index, every other accessor keeps its quantized encoding and values.
TEST(GltfWriteBack, QuantizedFileKeepsItsEncodingOutsideTheEdit) {
  const std::string dir = test::make_temp_dir("gltf-back-quantized");
  const std::string plain = test::character_scene().write(dir + "/in.gltf");
  const std::string input = dir + "/quantized.glb";
  gltf_transform("quantize", plain, input);
  const json in = as_numbers(input);
  ASSERT_NE(in["extensionsRequired"], json());
  Document doc = load_document(input);
  const int smile_target = doc.find_sculpt("smile");
  for (const GltfPartInfo& part : gltf_parts(doc))
    if (part.mesh == "Body") test::edit_sculpt(doc, smile_target, [&](Positions& p) { p.row(part.first_vertex).array() += 0.05; });
  const std::string out = dir + "/out.glb";
  save_document(doc, out);
  test::expect_valid_gltf(out, input);
  const json written = as_numbers(out);
  const json raw = file_json(input);
  const int body = [&] {
    for (size_t m = 0; m < raw["meshes"].size(); ++m)
      if (raw["meshes"][m]["name"] == "Body") return static_cast<int>(m);
    return -1;
  }();
  ASSERT_GE(body, 0);
  const int smile = raw["meshes"][body]["primitives"][0]["targets"][0]["POSITION"];
  expect_changes_only_in(in, written, {accessor_path(smile)});
  EXPECT_EQ(written["accessors"][smile]["componentType"], TINYGLTF_COMPONENT_TYPE_FLOAT);
  const int rest = raw["meshes"][body]["primitives"][0]["attributes"]["POSITION"];
  EXPECT_NE(written["accessors"][rest]["componentType"], TINYGLTF_COMPONENT_TYPE_FLOAT);  // still quantized
  const Document back = load_document(out);
  EXPECT_LT((back.sculpt_positions(back.find_sculpt("smile")) - doc.sculpt_positions(smile_target))
                .cwiseAbs().maxCoeff(), 1e-5);
}

// A skinned character made by Blender (tests/blender/export_rigged.py: armature, vertex groups,
// two shape keys, a bone-rotation action and a shape-key action), in SK_BLENDER_RIGGED. Editing
// one target changes that accessor only; adding one appends it and widens the `weights` track
// only. Compared as JSON with accessor data as numbers; validator clean.
TEST(Blender, RiggedCharacterWriteBackChangesOnlyTheEdit) {
  const char* rigged = std::getenv("SK_BLENDER_RIGGED");
  if (!rigged) GTEST_SKIP() << "reads Blender's rigged character; run ctest -L blender";
  const std::string input = rigged;
  const json raw = file_json(input);
  ASSERT_EQ(raw["skins"].size(), 1u);
  int weights_output = -1, trs_channels = 0;
  for (const json& animation : raw["animations"])
    for (const json& channel : animation["channels"]) {
      if (channel["target"]["path"] == "weights") weights_output = animation["samplers"][channel["sampler"].get<int>()]["output"];
      else ++trs_channels;
    }
  ASSERT_GE(weights_output, 0);
  ASSERT_GT(trs_channels, 0);
  const int bulge = raw["meshes"][0]["primitives"][0]["targets"][0]["POSITION"];
  const json in = as_numbers(input);
  const std::string dir = test::make_temp_dir("gltf-back-rigged");

  Document edited = load_document(input);
  ASSERT_EQ(target_names(edited), (std::vector<std::string>{"Bulge", "Flat"}));
  test::edit_sculpt(edited, edited.find_sculpt("Bulge"), [&](Positions& p) { p.row(0).array() += 0.05; });
  const std::string edited_out = dir + "/edited.glb";
  save_document(edited, edited_out);
  test::expect_valid_gltf(edited_out, input);
  expect_changes_only_in(in, as_numbers(edited_out), {accessor_path(bulge)});

  Document added = load_document(input);
  added.add_sculpt("Grow", added.rest * 1.05);
  const std::string added_out = dir + "/added.glb";
  save_document(added, added_out);
  test::expect_valid_gltf(added_out, input);
  const json written = as_numbers(added_out);
  expect_changes_only_in(in, written, {"/accessors/-", "/meshes/0/primitives/0/targets/-", "/meshes/0/extras/targetNames/-",
                                       "/meshes/0/weights/-", accessor_path(weights_output)});
  EXPECT_EQ(written["animations"], in["animations"]);
  EXPECT_EQ(written["skins"], in["skins"]);
}

// Writes the write-back files Blender checks (tests/blender/writeback_check.py): the
// AnimatedMorphCube with a target added (weights action), the skinned simple_skin with a target
// (vertex groups, TRS action), and Blender's own character scene (SK_BLENDER_SCENE: linked
// duplicates, per-object keys, UVs) with the body's first key edited and a key added.
TEST(Blender, WriteBackFilesForImport) {
  const char* dir = std::getenv("SK_BLENDER_OUT");
  const char* scene = std::getenv("SK_BLENDER_SCENE");
  if (!dir || !scene) GTEST_SKIP() << "writes files for the Blender write-back check; run ctest -L blender";
  Document cube = load_document(kMorphCube);
  Positions puff = cube.rest;
  puff.row(0) *= 1.25;
  cube.add_sculpt("puff", puff);
  save_document(cube, std::string(dir) + "/writeback_cube.glb");

  Document skin = load_document(kAssimp + "/simple_skin/simple_skin.gltf");
  skin.add_sculpt("bulge", skin.rest * 1.1);
  save_document(skin, std::string(dir) + "/writeback_skin.glb");

  Document character = load_document(scene);
  const GltfPartInfo body = gltf_parts(character)[0];
  test::edit_sculpt(character, 0, [&](Positions& first) {
    first.middleRows(body.first_vertex, body.vertex_count).col(1).array() += 0.01;
  });
  Positions grow = character.rest;
  grow.middleRows(body.first_vertex, body.vertex_count) *= 1.05;
  character.sculpts.insert(character.sculpts.begin(), {"Grow", SculptShape(character.rest, grow)});
  save_document(character, std::string(dir) + "/writeback_scene.glb");
  for (const std::string name : {"cube", "skin", "scene"})
    test::expect_valid_gltf(std::string(dir) + "/writeback_" + name + ".glb",
                 name == "cube" ? kMorphCube : name == "skin" ? kAssimp + "/simple_skin/simple_skin.gltf" : scene);
}

}  // namespace
}  // namespace sk
