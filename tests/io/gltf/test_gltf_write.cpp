// Writing a glTF scene back (core/io/gltf/write.cpp): world-space edits go back to each mesh's
// own space (mirrored nodes included), the rest of the scene stays as it was, a target goes only
// on the meshes that had it or that a sculpt moves, shared meshes take the edited instance (the
// first of two different edits, with a warning), transfer on a scene equals transfer on the same
// characters flattened to one mesh, and OBJ documents keep their UVs, normals and material groups.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include "core/base/atomic_file.h"
#include "core/base/error.h"
#include "core/io/gltf/accessor.h"
#include "core/io/gltf/gltf.h"
#include "core/io/gltf/source.h"
#include "core/io/io.h"
#include "core/io/obj.h"
#include "tests/io/gltf/scene_fixture.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

namespace fs = std::filesystem;
using test::SceneBuilder;

double max_difference(const Positions& a, const Positions& b) { return (a - b).cwiseAbs().maxCoeff(); }

GltfPartInfo part_named(const Document& doc, const std::string& node) {
  for (const GltfPartInfo& part : gltf_parts(doc))
    if (part.node == node) return part;
  ADD_FAILURE() << "no part " << node;
  return {};
}

// The part's rows of a document matrix (a view: writes go to `x`).
auto part_rows(Positions& x, const GltfPartInfo& part) { return x.middleRows(part.first_vertex, part.vertex_count); }
Positions part_rows(const Positions& x, const GltfPartInfo& part) {
  return x.middleRows(part.first_vertex, part.vertex_count);
}

int mesh_index(const tinygltf::Model& model, const std::string& name) {
  for (size_t m = 0; m < model.meshes.size(); ++m)
    if (model.meshes[m].name == name) return static_cast<int>(m);
  ADD_FAILURE() << "no mesh " << name;
  return 0;
}

std::vector<std::string> target_names(const tinygltf::Mesh& mesh) {
  std::vector<std::string> names;
  if (!mesh.extras.Has("targetNames")) return names;
  const auto& list = mesh.extras.Get("targetNames");
  for (size_t i = 0; i < list.ArrayLen(); ++i) names.push_back(list.Get(static_cast<int>(i)).Get<std::string>());
  return names;
}

struct Loaded {
  std::string dir;
  SceneBuilder scene;
  Document doc;
};

Loaded load_character(const std::string& name) {
  Loaded l{test::make_temp_dir(name), test::character_scene(), {}};
  l.doc = load_document(l.scene.write(l.dir + "/character.gltf"));
  return l;
}

TEST(GltfWriteScene, WorldSpaceEditsGoBackToMeshSpaceAndTheSceneStays) {
  Loaded l = load_character("gltf-write-local");
  Document& doc = l.doc;
  const GltfPartInfo body = part_named(doc, "BodyNode");
  // An edit in world space on the body (rotated, non-uniformly scaled) and on the mirrored eye.
  const Eigen::RowVector3d push(0.01, -0.02, 0.03);
  test::edit_sculpt(doc, 0, [&](Positions& smile) { smile.row(body.first_vertex + 2) += push; });
  const std::string out = l.dir + "/edited.glb";
  save_document(doc, out);
  test::expect_valid_gltf(out, l.dir + "/character.gltf");
  const Document back = load_document(out);
  ASSERT_EQ(back.num_vertices(), doc.num_vertices());
  EXPECT_LT(max_difference(back.rest, doc.rest), 1e-6);
  ASSERT_EQ(back.sculpts.size(), doc.sculpts.size());
  for (size_t s = 0; s < doc.sculpts.size(); ++s)
    EXPECT_LT(max_difference(back.sculpt_positions(s), doc.sculpt_positions(s)), 1e-6) << doc.sculpts[s].name;
  // In the file: the body's smile delta is the world push through the inverse of the body's
  // linear part (scale (2, 1, 0.5), then 90° about z): world (a, b, c) → mesh (b/2, −a, 2c).
  const tinygltf::Model& m = back.gltf->model;
  const int body_mesh = mesh_index(m, "Body");
  const Positions local = file_welded_deltas(*back.gltf, body_mesh, 0, out).cast<double>();
  const Positions before = file_welded_deltas(*doc.gltf, body_mesh, 0, doc.path).cast<double>();
  const Positions change = local - before;
  int changed_rows = 0;
  for (int v = 0; v < change.rows(); ++v)
    if (change.row(v).norm() > 1e-6) {  // the others move by float32 rounding at most
      ++changed_rows;
      EXPECT_LT((change.row(v) - Eigen::RowVector3d(push[1] / 2, -push[0], 2 * push[2])).norm(), 1e-6);
    }
  EXPECT_EQ(changed_rows, 1);
  // Nodes, the untouched meshes' positions and the hat's (absent) targets are as in the input.
  const tinygltf::Model& in = l.scene.model;
  ASSERT_EQ(m.nodes.size(), in.nodes.size());
  for (size_t n = 0; n < in.nodes.size(); ++n) {
    EXPECT_EQ(m.nodes[n].translation, in.nodes[n].translation);
    EXPECT_EQ(m.nodes[n].rotation, in.nodes[n].rotation);
    EXPECT_EQ(m.nodes[n].scale, in.nodes[n].scale);
    EXPECT_EQ(m.nodes[n].children, in.nodes[n].children);
  }
  for (const std::string name : {"Body", "Eye", "Hat"}) {
    const int k = mesh_index(m, name);
    EXPECT_TRUE(file_welded_rest(*back.gltf, k) == file_welded_rest(*doc.gltf, k)) << name;
  }
  EXPECT_TRUE(m.meshes[mesh_index(m, "Hat")].primitives[0].targets.empty());
}

TEST(GltfWriteScene, TargetsOnlyWhereTheyWereOrWhereTheSculptMoves) {
  Loaded l = load_character("gltf-write-targets");
  Document& doc = l.doc;
  const GltfPartInfo hat = part_named(doc, "HatNode");
  Positions lift = doc.rest;
  lift.middleRows(hat.first_vertex, hat.vertex_count).col(2).array() += 0.5;
  doc.add_sculpt("hat_lift", lift);
  doc.add_sculpt("untouched", doc.rest);  // moves nothing: kept on the first mesh
  EXPECT_EQ(gltf_meshes_with_sculpt(doc, 3), std::vector<std::string>{"Hat"});
  const std::string out = l.dir + "/targets.gltf";
  save_document(doc, out);
  test::expect_valid_gltf(out, l.dir + "/character.gltf");
  const Document back = load_document(out);
  const tinygltf::Model& m = back.gltf->model;
  const std::map<std::string, std::vector<std::string>> expected = {
      {"Body", {"smile", "frown", "untouched"}}, {"Eye", {"blink"}}, {"Hat", {"hat_lift"}}};
  for (const auto& [name, targets] : expected) {
    SCOPED_TRACE(name);
    const tinygltf::Mesh& mesh = m.meshes[mesh_index(m, name)];
    EXPECT_EQ(target_names(mesh), targets);
    EXPECT_EQ(mesh.weights.size(), targets.size());
    for (const auto& prim : mesh.primitives) {
      ASSERT_EQ(prim.targets.size(), targets.size());
      for (size_t t = 0; t < targets.size(); ++t)
        EXPECT_EQ(m.accessors[prim.targets[t].at("POSITION")].name, targets[t]);
    }
  }
  ASSERT_EQ(back.sculpts.size(), 5u);
  for (const Sculpt& s : doc.sculpts) {
    const int k = back.find_sculpt(s.name);
    ASSERT_GE(k, 0) << s.name;
    EXPECT_LT(max_difference(back.sculpt_positions(k), s.shape.positions(doc.rest)), 1e-6) << s.name;
  }
}

TEST(GltfWriteScene, KeptTargetsKeepTheirWeights) {
  const std::string dir = test::make_temp_dir("gltf-write-weights");
  SceneBuilder scene = test::character_scene();
  scene.model.meshes[0].weights = {0.25, 0.75};
  scene.model.nodes[0].weights = {0.5, 1.0};
  Document doc = load_document(scene.write(dir + "/weights.gltf"));
  doc.sculpts.erase(doc.sculpts.begin());  // smile goes
  const GltfPartInfo body = part_named(doc, "BodyNode");
  Positions grow = doc.rest;
  part_rows(grow, body) *= 1.1;
  doc.add_sculpt("grow", grow);
  save_document(doc, dir + "/out.glb");
  test::expect_valid_gltf(dir + "/out.glb", dir + "/weights.gltf");
  const Document back = load_document(dir + "/out.glb");
  const tinygltf::Model& m = back.gltf->model;
  EXPECT_EQ(target_names(m.meshes[0]), (std::vector<std::string>{"frown", "grow"}));
  EXPECT_EQ(gltf_meshes_with_sculpt(back, back.find_sculpt("grow")), std::vector<std::string>{"Body"});
  EXPECT_EQ(m.meshes[0].weights, (std::vector<double>{0.75, 0.0}));
  EXPECT_EQ(m.nodes[0].weights, (std::vector<double>{1.0, 0.0}));
}

// A mesh shown by two nodes holds one shape: the instance that was edited is written, and
// reading back shows the edit on both; when both were edited differently, the first instance in
// scene order wins and the write says so in one warning naming the file, mesh, nodes and shape.
TEST(GltfWriteScene, SharedMeshTakesTheEditedInstanceAndTheFirstOfTwoEdits) {
  Loaded l = load_character("gltf-write-instances");
  Document& doc = l.doc;
  const GltfPartInfo left = part_named(doc, "EyeL"), right = part_named(doc, "EyeR");
  ASSERT_TRUE(right.mirrored);
  ASSERT_LT(left.first_vertex, right.first_vertex);  // EyeL is the first instance
  Positions blink = doc.sculpt_positions(2);
  const Positions left_before = part_rows(blink, left) - part_rows(doc.rest, left);
  part_rows(blink, right).col(0).array() += 0.01;  // the mirrored eye, in world x
  doc.set_sculpt_positions(2, blink);
  const std::string out = l.dir + "/one_eye.glb";
  EXPECT_TRUE(save_document(doc, out).empty());
  test::expect_valid_gltf(out, l.dir + "/character.gltf");
  const Document back = load_document(out);
  EXPECT_LT(max_difference(part_rows(back.sculpt_positions(2), right), part_rows(blink, right)), 1e-6);
  // The left eye follows: its change is the same mesh-space change through its own transform.
  const Positions left_after = part_rows(back.sculpt_positions(2), left) - part_rows(back.rest, left);
  EXPECT_GT(max_difference(left_after, left_before), 1e-4);
  const Positions right_change = part_rows(back.sculpt_positions(2), right) - part_rows(doc.sculpt_positions(2), right);
  EXPECT_LT(right_change.cwiseAbs().maxCoeff(), 1e-6);

  part_rows(blink, left).col(1).array() += 0.02;  // now both eyes, differently
  doc.set_sculpt_positions(2, blink);
  const std::string both = l.dir + "/two_eyes.glb";
  const std::vector<std::string> warnings = save_document(doc, both);
  test::expect_valid_gltf(both, l.dir + "/character.gltf");
  ASSERT_EQ(warnings.size(), 1u);
  const std::string& warning = warnings[0];
  EXPECT_EQ(warning.rfind(both + ": mesh 'Eye' is shared by 'EyeL' and 'EyeR'", 0), 0u) << warning;
  EXPECT_NE(warning.find("'blink'"), std::string::npos) << warning;
  EXPECT_EQ(warning.find('\n'), std::string::npos);
  // The left eye's edit is in the file; the right eye shows it through its own transform.
  const Document first_wins = load_document(both);
  EXPECT_LT(max_difference(part_rows(first_wins.sculpt_positions(2), left), part_rows(blink, left)), 1e-6);
  const Positions right_written = part_rows(first_wins.sculpt_positions(2), right) - part_rows(first_wins.rest, right);
  EXPECT_GT(max_difference(right_written, part_rows(blink, right) - part_rows(doc.rest, right)), 1e-3);
  // Only the shape the instances disagree on is named.
  EXPECT_EQ(warning.find("'smile'"), std::string::npos) << warning;
}

// Transfer onto a scene whose eyes share a mesh, from a source that moves the two eyes
// differently: the CLI writes the output (first instance wins) and prints one warning line
// naming the output file.
TEST(GltfWriteScene, TransferOntoSharedMeshWarnsAndWrites) {
  Loaded l = load_character("gltf-write-instance-transfer");
  Document flat;
  flat.topology = l.doc.topology;
  flat.rest = l.doc.rest;
  Positions wink = l.doc.rest;
  part_rows(wink, part_named(l.doc, "EyeL")).col(2).array() += 0.05;  // world z
  part_rows(wink, part_named(l.doc, "EyeR")).col(0).array() += 0.05;  // world x
  flat.add_sculpt("wink", wink);
  const std::string source = l.dir + "/source.glb";
  save_document(flat, source);
  test::expect_valid_gltf(source, l.dir + "/character.gltf");
  const std::string target = l.scene.write(l.dir + "/target.gltf");
  const std::string out = l.dir + "/out.glb";
  const test::CommandResult r = test::run_cli("transfer --source " + test::quoted(source) + " --target " +
                                              test::quoted(target) + " -o " + test::quoted(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string warning_lines;
  for (std::stringstream lines(r.err); std::getline(lines, warning_lines);)
    if (warning_lines.find("warning") != std::string::npos) break;
  EXPECT_EQ(warning_lines.rfind("sculptkit-cli: warning: " + out + ": mesh 'Eye' is shared by 'EyeL' and 'EyeR'", 0), 0u) << r.err;
  EXPECT_NE(warning_lines.find("'wink'"), std::string::npos) << r.err;
  const Document back = load_document(out);
  const int wink_index = back.find_sculpt("wink");
  ASSERT_GE(wink_index, 0);
  // The first instance (EyeL) wins: it moves as in the source; EyeR shows the same mesh-space
  // edit through its own (mirrored) transform, not the source's EyeR edit.
  const Positions& written = back.sculpt_positions(wink_index);
  const GltfPartInfo left = part_named(back, "EyeL"), right = part_named(back, "EyeR");
  EXPECT_LT(max_difference(part_rows(written, left), part_rows(wink, left)), 1e-3);
  EXPECT_GT(max_difference(part_rows(written, right), part_rows(wink, right)), 1e-2);
}

// ---- transfer on scenes == transfer on the same characters flattened to one mesh ----

// The character without shared meshes (each eye its own mesh), with per-variant transforms:
// the target turns the eyes and scales the body.
SceneBuilder transfer_character(bool target) {
  SceneBuilder b;
  std::vector<Eigen::Vector3f> smile(8, Eigen::Vector3f::Zero()), blink(8, Eigen::Vector3f::Zero());
  for (int i = 4; i < 8; ++i) smile[i] = Eigen::Vector3f(0.1f, 0.2f * float(i & 1), 0.05f);
  blink[7] = Eigen::Vector3f(0, -0.25f, 0.1f);
  const bool src = !target;
  const int body = b.add_cube_mesh("Body", {0, 0, 0}, src ? std::vector<test::NamedDeltas>{{"smile", smile}} : std::vector<test::NamedDeltas>{});
  const int eye_l = b.add_cube_mesh("EyeL", {-0.5f, -0.5f, -0.5f}, src ? std::vector<test::NamedDeltas>{{"blink", blink}} : std::vector<test::NamedDeltas>{});
  const int eye_r = b.add_cube_mesh("EyeR", {-0.5f, -0.5f, -0.5f}, src ? std::vector<test::NamedDeltas>{{"blink", blink}} : std::vector<test::NamedDeltas>{});
  const double s = std::sqrt(0.5);
  const int n_body = b.add_node("Body", body, {1, 2, 3}, {0, 0, s, s}, target ? std::vector<double>{2.4, 1.3, 0.5} : std::vector<double>{2, 1, 0.5});
  const int n_l = b.add_node("EyeL", eye_l, {0.25, 1.5, 0.5}, target ? std::vector<double>{0.3, 0.1, 0, 0.9486833} : std::vector<double>{s, 0, 0, s}, {0.2, 0.2, 0.2});
  const int n_r = b.add_node("EyeR", eye_r, {0.75, 1.5, 0.5}, target ? std::vector<double>{0, 0.6, 0, 0.8} : std::vector<double>{}, {-0.2, 0.2, 0.2});
  b.add_root(n_body);
  b.add_child(n_body, n_l);
  b.add_child(n_body, n_r);
  return b;
}

// The document as a one-mesh file in world space (no scene kept).
std::string flattened(const Document& doc, const std::string& path) {
  Document flat;
  flat.topology = doc.topology;
  flat.rest = doc.rest;
  flat.sculpts = doc.sculpts;
  save_document(flat, path);
  test::expect_valid_gltf(path);
  return path;
}

TEST(GltfWriteScene, TransferOnScenesEqualsTransferOnFlattenedCharacters) {
  const std::string dir = test::make_temp_dir("gltf-write-transfer");
  const std::string source = transfer_character(false).write(dir + "/source.gltf");
  const std::string target = transfer_character(true).write(dir + "/target.gltf");
  const std::string flat_source = flattened(load_document(source), dir + "/flat_source.glb");
  const std::string flat_target = flattened(load_document(target), dir + "/flat_target.glb");
  for (const auto& [src, tgt, out] : {std::tuple{source, target, dir + "/scene_out.glb"},
                                      std::tuple{flat_source, flat_target, dir + "/flat_out.glb"}}) {
    const test::CommandResult r = test::run_cli("transfer --source " + test::quoted(src) + " --target " +
                                                test::quoted(tgt) + " -o " + test::quoted(out));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const Document scene = load_document(dir + "/scene_out.glb");
  const Document flat = load_document(dir + "/flat_out.glb");
  ASSERT_EQ(scene.num_vertices(), flat.num_vertices());
  EXPECT_LT(max_difference(scene.rest, flat.rest), 1e-6);
  ASSERT_EQ(scene.sculpts.size(), 2u);
  ASSERT_EQ(flat.sculpts.size(), 2u);
  double moved = 0;
  for (size_t s = 0; s < 2; ++s) {
    EXPECT_EQ(scene.sculpts[s].name, flat.sculpts[s].name);
    EXPECT_LT(max_difference(scene.sculpt_positions(s), flat.sculpt_positions(s)), 1e-5) << scene.sculpts[s].name;
    moved = std::max(moved, max_difference(scene.sculpt_positions(s), scene.rest));
  }
  EXPECT_GT(moved, 0.05);
  // Per-mesh targets on the target scene: smile on the body only, blink on the eyes only.
  EXPECT_EQ(gltf_meshes_with_sculpt(scene, scene.find_sculpt("smile")), std::vector<std::string>{"Body"});
  EXPECT_EQ(gltf_meshes_with_sculpt(scene, scene.find_sculpt("blink")), (std::vector<std::string>{"EyeL", "EyeR"}));
}

// ---- OBJ documents to glTF: UVs split at seams and welded back, normals, material groups ----

// A glTF vertex as (document vertex, u, v in OBJ's convention), from a file sculptkit wrote.
using UvCorner = std::tuple<int, double, double>;

std::set<UvCorner> gltf_uv_corners(const tinygltf::Model& model, const std::string& where) {
  std::set<UvCorner> corners;
  for (const auto& prim : model.meshes.at(0).primitives) {
    const AccessorValues id = read_accessor(model, prim.attributes.at(kDocumentVertexAttribute), where);
    const AccessorValues uv = read_accessor(model, prim.attributes.at("TEXCOORD_0"), where);
    EXPECT_EQ(id.count, uv.count);
    for (int i = 0; i < id.count; ++i)
      corners.insert({static_cast<int>(id.values[i]), uv.values[2 * i], 1.0 - uv.values[2 * i + 1]});
  }
  return corners;
}

// The same from the OBJ itself: every face corner's (vertex, vt), rounded to float like the file.
std::set<UvCorner> obj_uv_corners(const Document& obj_doc) {
  std::set<UvCorner> corners;
  const ObjSource& obj = *obj_doc.obj;
  const auto& vertices = obj_doc.topology->face_vertices();
  for (size_t c = 0; c < vertices.size(); ++c) {
    const int t = obj.corner_texcoord[c];
    corners.insert({vertices[c], static_cast<float>(obj.texcoords[2 * t]),
                    1.0 - static_cast<double>(static_cast<float>(1.0 - obj.texcoords[2 * t + 1]))});
  }
  return corners;
}

void expect_same_faces(const Topology& a, const Topology& b) {
  ASSERT_EQ(a.num_faces(), b.num_faces());
  EXPECT_EQ(a.face_vertices(), b.face_vertices());
  EXPECT_EQ(a.face_start(), b.face_start());
}

// Three quads in a row; the middle one (material B, between two A faces) has its own UVs on its
// left edge (a seam through vertices 2 and 6), the right quad has file normals, vertex 9 is used
// by no face.
constexpr const char* kSeamObj =
    "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\nv 3 1 0\nv 5 5 5\n"
    "vt 0 0\nvt 0.25 0\nvt 0.25 0.5\nvt 0 0.5\nvt 0.5 0\nvt 0.5 0.5\nvt 0.75 0\nvt 0.75 0.5\n"
    "vt 1 0\nvt 1 0.5\nvn 0 0 2\n"
    "usemtl A\nf 1/1 2/2 6/3 5/4\nusemtl B\nf 2/5 3/7 7/8 6/6\nusemtl A\nf 3/7/1 4/9/1 8/10/1 7/8/1\n";

TEST(GltfWriteObj, UvSeamsSplitOnWriteAndWeldBackOnRead) {
  const std::string dir = test::make_temp_dir("gltf-obj-seams");
  std::ofstream(dir + "/rest.obj") << kSeamObj;
  Document doc = load_document(dir + "/rest.obj");
  Positions lifted = doc.rest;
  lifted(6, 2) = 0.5;  // vertex 7 up, on a seam-free edge shared by B and the second A
  doc.add_sculpt("lift", lifted);
  save_document(doc, dir + "/out.glb");
  test::expect_valid_gltf(dir + "/out.glb");

  const Document back = load_document(dir + "/out.glb");
  ASSERT_EQ(back.num_vertices(), 9);
  expect_same_faces(*back.topology, *doc.topology);  // the A, B, A order comes back
  EXPECT_LT(max_difference(back.rest, doc.rest), 1e-7);
  ASSERT_EQ(back.sculpts.size(), 1u);
  EXPECT_LT(max_difference(back.sculpt_positions(0), lifted), 1e-7);

  const tinygltf::Model& model = back.gltf->model;
  ASSERT_EQ(model.meshes.size(), 1u);
  const auto& prims = model.meshes[0].primitives;
  ASSERT_EQ(prims.size(), 2u);  // one per material group
  ASSERT_EQ(model.materials.size(), 2u);
  EXPECT_EQ(model.materials[prims[0].material].name, "A");
  EXPECT_EQ(model.materials[prims[1].material].name, "B");
  for (const auto& prim : prims) {
    ASSERT_EQ(prim.targets.size(), 1u);
    EXPECT_TRUE(prim.attributes.count("NORMAL"));
  }
  EXPECT_EQ(target_names(model.meshes[0]), std::vector<std::string>{"lift"});
  EXPECT_EQ(model.meshes[0].weights.size(), 1u);
  // A: 8 corners of two faces + the unused vertex; B: its 4 corners. Vertex 2 (index 1) is on
  // the seam: one copy per side, each with its side's UV; vertex 3 (index 2) has the same UV on
  // both sides but a file normal on one, so it is split too.
  EXPECT_EQ(gltf_file_vertex_count(back), 13);
  const std::set<UvCorner> uv = gltf_uv_corners(model, dir);
  EXPECT_EQ(uv.count({1, 0.25, 0.0}) + uv.count({1, 0.5, 0.0}), 2u);
  std::set<UvCorner> without_isolated = uv;
  EXPECT_EQ(without_isolated.erase({8, 0.0, 0.0}), 1u);
  EXPECT_EQ(without_isolated, obj_uv_corners(doc));
  // File normals where the OBJ has them (normalised), vertex normals elsewhere.
  const AccessorValues normals = read_accessor(model, prims[0].attributes.at("NORMAL"), dir);
  const AccessorValues ids = read_accessor(model, prims[0].attributes.at(kDocumentVertexAttribute), dir);
  int file_normals = 0;
  for (int i = 0; i < normals.count; ++i) {
    EXPECT_NEAR(std::abs(normals.values[3 * i + 2]), 1.0, 1e-6) << "vertex " << ids.values[i];
    file_normals += ids.values[i] == 3 && normals.values[3 * i + 2] == 1.0;
  }
  EXPECT_EQ(file_normals, 1);

  // Written again from the glTF document, the split layout and the welded document stay.
  save_document(back, dir + "/again.glb");
  test::expect_valid_gltf(dir + "/again.glb");
  const Document again = load_document(dir + "/again.glb");
  EXPECT_EQ(again.num_vertices(), 9);
  expect_same_faces(*again.topology, *doc.topology);
  EXPECT_EQ(gltf_file_vertex_count(again), 13);
  EXPECT_LT(max_difference(again.sculpt_positions(0), lifted), 1e-7);
}

// ---- pack: a rest OBJ and sculpt OBJs as one glTF ----

TEST(GltfWritePack, SculptObjsBecomeNamedTargetsAndComeBackExactly) {
  const std::string dir = test::make_temp_dir("gltf-pack");
  const std::string ict = test::ict_dir();
  const std::vector<std::string> names = {"jawOpen", "eyeBlink_L", "mouthSmile_R"};
  std::string sculpt_args;
  for (const std::string& name : names) sculpt_args += " --sculpt " + test::quoted(ict + "/" + name + ".obj");
  const std::string rest = ict + "/generic_neutral_mesh.obj";
  const std::string out = dir + "/packed.glb";
  const test::CommandResult r =
      test::run_cli("pack --rest " + test::quoted(rest) + sculpt_args + " -o " + test::quoted(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Document packed = load_document(out);
  const Document rest_doc = load_document(rest);
  expect_same_faces(*packed.topology, *rest_doc.topology);
  ASSERT_EQ(packed.num_vertices(), rest_doc.num_vertices());
  // UVs: one glTF vertex per distinct (vertex, vt) corner of the OBJ, welded back on read.
  EXPECT_EQ(gltf_uv_corners(packed.gltf->model, out), obj_uv_corners(rest_doc));
  std::set<std::pair<int, int>> vertex_and_vt;  // the split keeps vt indices apart, equal values too
  for (size_t c = 0; c < rest_doc.obj->corner_texcoord.size(); ++c)
    vertex_and_vt.insert({rest_doc.topology->face_vertices()[c], rest_doc.obj->corner_texcoord[c]});
  EXPECT_EQ(static_cast<size_t>(gltf_file_vertex_count(packed)), vertex_and_vt.size());
  // One primitive per usemtl group, in the file's order, each with every target.
  const tinygltf::Model& model = packed.gltf->model;
  ASSERT_EQ(model.meshes[0].primitives.size(), rest_doc.obj->materials.size());
  for (size_t p = 0; p < model.meshes[0].primitives.size(); ++p) {
    const auto& prim = model.meshes[0].primitives[p];
    EXPECT_EQ(model.materials.at(prim.material).name, rest_doc.obj->materials[p]);
    EXPECT_EQ(prim.targets.size(), names.size());
  }
  EXPECT_EQ(target_names(model.meshes[0]), names);
  EXPECT_LT(max_difference(packed.rest, rest_doc.rest), 1e-5);  // float32 of ~30 cm coordinates
  ASSERT_EQ(packed.sculpts.size(), names.size());
  for (size_t s = 0; s < names.size(); ++s) {
    EXPECT_EQ(packed.sculpts[s].name, names[s]);
    // Written back as an OBJ in the rest's layout, each sculpt matches its input file.
    const std::string back = dir + "/" + names[s] + ".obj";
    write_obj_shape(rest_doc, packed.sculpt_positions(s), back);
    const Document input = load_document(ict + "/" + names[s] + ".obj");
    EXPECT_LT(max_difference(load_document(back).rest, input.rest), 1e-5);
    // Exported from the packed document itself (a plain OBJ), too.
    const std::string exported = dir + "/exported_" + names[s] + ".obj";
    write_obj_shape(packed, packed.sculpt_positions(s), exported);
    const Document exported_doc = load_document(exported);
    EXPECT_LT(max_difference(exported_doc.rest, input.rest), 1e-5);
    expect_same_faces(*exported_doc.topology, *input.topology);
  }
  // info lists every sculpt on the one mesh.
  const test::CommandResult info = test::run_cli("info " + test::quoted(out));
  ASSERT_EQ(info.exit_code, 0) << info.err;
  for (const std::string& name : names)
    EXPECT_NE(info.out.find("  " + name + "  max displacement"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find(std::to_string(rest_doc.num_vertices()) + " welded (" + std::to_string(vertex_and_vt.size()) +
                          " in the file)"),
            std::string::npos)
      << info.out;
  // A sculpt of other connectivity is refused with one line naming it, nothing written.
  const std::string grid = dir + "/grid.obj";
  std::ofstream(grid) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const test::CommandResult bad = test::run_cli("pack --rest " + test::quoted(rest) + " --sculpt " +
                                                test::quoted(grid) + " -o " + test::quoted(dir + "/bad.glb"));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(test::count_lines(bad.err), 1) << bad.err;
  EXPECT_NE(bad.err.find(grid), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir + "/bad.glb"));
}

}  // namespace
}  // namespace sk
