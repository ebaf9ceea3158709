// The glTF scene graph in world space (core/io/gltf/scene.h and the reader): node transforms
// composed down the tree, linked duplicates as one part per node, mirrored parts facing outwards,
// document-wide sculpt names, and hostile node graphs refused with one line naming the file.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>

#include "core/base/error.h"
#include "core/io/gltf/gltf.h"
#include "core/io/gltf/scene.h"
#include "core/io/gltf/source.h"
#include "core/io/io.h"
#include "tests/io/gltf/scene_fixture.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

using test::SceneBuilder;

// Independent of node_local_matrix: Eigen's affine composition T · R · S.
Eigen::Matrix4d trs(const std::vector<double>& t, const std::vector<double>& r, const std::vector<double>& s) {
  Eigen::Affine3d a = Eigen::Affine3d::Identity();
  if (!t.empty()) a.translate(Eigen::Vector3d(t[0], t[1], t[2]));
  if (!r.empty()) a.rotate(Eigen::Quaterniond(r[3], r[0], r[1], r[2]));
  if (!s.empty()) a.scale(Eigen::Vector3d(s[0], s[1], s[2]));
  return a.matrix();
}

Eigen::Matrix4d node_trs(const tinygltf::Node& n) { return trs(n.translation, n.rotation, n.scale); }

// Signed volume of a closed part (faces over its vertices): positive when its faces face outwards.
double signed_volume(const Document& doc, int first, int count) {
  double volume = 0;
  for (int f = 0; f < doc.topology->num_faces(); ++f) {
    const auto face = doc.topology->face(f);
    if (face[0] < first || face[0] >= first + count) continue;
    const Eigen::Vector3d a = doc.rest.row(face[0]);
    for (size_t k = 1; k + 1 < face.size(); ++k)
      volume += a.dot(Eigen::Vector3d(doc.rest.row(face[k])).cross(Eigen::Vector3d(doc.rest.row(face[k + 1])))) / 6;
  }
  return volume;
}

TEST(GltfScene, NodeMatrixFromTrsAndFromMatrix) {
  tinygltf::Node n;
  n.translation = {1, -2, 3};
  n.rotation = {0.1, 0.7, -0.2, 0.6};  // not unit: normalized as Blender does
  n.scale = {2, 0.5, -1};
  const double len = std::sqrt(0.01 + 0.49 + 0.04 + 0.36);
  const Eigen::Matrix4d expected = trs(n.translation, {0.1 / len, 0.7 / len, -0.2 / len, 0.6 / len}, n.scale);
  EXPECT_LT((node_local_matrix(n, 0, "x.gltf") - expected).cwiseAbs().maxCoeff(), 1e-12);
  tinygltf::Node m;
  m.matrix.assign(expected.data(), expected.data() + 16);  // column-major, as glTF
  EXPECT_EQ(node_local_matrix(m, 0, "x.gltf"), expected);
  n.scale = {1, 2};
  EXPECT_THROW(node_local_matrix(n, 0, "x.gltf"), Error);
}

TEST(GltfScene, PartsAreInWorldSpaceOnePerNode) {
  const std::string dir = test::make_temp_dir("gltf-scene-world");
  const SceneBuilder scene = test::character_scene();
  const Document doc = load_document(scene.write(dir + "/character.gltf"));
  const auto& nodes = scene.model.nodes;
  const std::vector<Eigen::Matrix4d> world = {
      node_trs(nodes[0]), node_trs(nodes[0]) * node_trs(nodes[1]), node_trs(nodes[0]) * node_trs(nodes[2]),
      node_trs(nodes[3])};
  const std::vector<Eigen::Vector3f> origins = {{0, 0, 0}, {-0.5f, -0.5f, -0.5f}, {-0.5f, -0.5f, -0.5f}, {0, 0, 0}};
  const std::vector<GltfPartInfo> parts = gltf_parts(doc);
  ASSERT_EQ(parts.size(), 4u);  // depth first: body, its two eyes, then the hat
  EXPECT_EQ(parts[1].mesh, "Eye");
  EXPECT_EQ(parts[2].mesh, "Eye");
  EXPECT_EQ(parts[1].node, "EyeL");
  EXPECT_EQ(parts[3].node, "HatNode");
  EXPECT_EQ(doc.num_vertices(), 32);
  EXPECT_EQ(doc.topology->num_components(), 4);
  const int order[4] = {0, 1, 2, 3};
  for (int p : order) {
    SCOPED_TRACE(parts[p].node);
    ASSERT_EQ(parts[p].vertex_count, 8);
    EXPECT_EQ(parts[p].mirrored, p == 2);
    const auto corners = test::cube_corners(origins[p]);
    // The weld keeps first-use order; match every part vertex with its transformed corner.
    for (int v = parts[p].first_vertex; v < parts[p].first_vertex + 8; ++v) {
      double nearest = 1e9;
      for (const auto& c : corners)
        nearest = std::min(nearest, (doc.rest.row(v).transpose() -
                                     (world[p] * c.cast<double>().homogeneous()).head<3>()).norm());
      EXPECT_LT(nearest, 1e-6) << v;
    }
    EXPECT_GT(signed_volume(doc, parts[p].first_vertex, 8), 0) << "faces point inwards";
  }
  // One exact corner: body corner (1,1,1) scaled (2,1,0.5), turned 90° about z, moved (1,2,3).
  bool found = false;
  for (int v = 0; v < 8; ++v) found = found || (doc.rest.row(v) - Eigen::RowVector3d(0, 4, 3.5)).norm() < 1e-9;
  EXPECT_TRUE(found);
}

TEST(GltfScene, SculptsAreDocumentWideAndCarriedPerMesh) {
  const std::string dir = test::make_temp_dir("gltf-scene-sculpts");
  const SceneBuilder scene = test::character_scene();
  const Document doc = load_document(scene.write(dir + "/character.gltf"));
  ASSERT_EQ(doc.sculpts.size(), 3u);
  EXPECT_EQ(doc.sculpts[0].name, "smile");
  EXPECT_EQ(doc.sculpts[1].name, "frown");
  EXPECT_EQ(doc.sculpts[2].name, "blink");
  EXPECT_EQ(gltf_meshes_with_sculpt(doc, 0), std::vector<std::string>{"Body"});
  EXPECT_EQ(gltf_meshes_with_sculpt(doc, 2), std::vector<std::string>{"Eye"});
  const auto parts = gltf_parts(doc);
  // Meshes without a target keep their rest in that sculpt; deltas are in world space.
  auto part_delta = [&](int sculpt, int part) -> Positions {
    return (doc.sculpt_positions(sculpt) - doc.rest).middleRows(parts[part].first_vertex, 8);
  };
  EXPECT_EQ(part_delta(0, 3).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(part_delta(2, 0).cwiseAbs().maxCoeff(), 0.0);
  // Body: smile (0.1, 0.2, 0.05) scaled (2,1,0.5) → (0.2, 0.2, 0.025), turned about z → (−0.2, 0.2, 0.025).
  const Eigen::RowVector3d smile(-0.2, 0.2, 0.025);
  int moved = 0;
  for (int v = 0; v < 8; ++v)
    if (part_delta(0, 0).row(v).norm() > 0) {
      EXPECT_LT((part_delta(0, 0).row(v) - smile).norm(), 1e-7);
      ++moved;
    }
  EXPECT_EQ(moved, 4);
  // The mirrored eye's blink: (0, −0.25, 0) → scaled 0.2 and then by the body's transform.
  const Eigen::Vector3d blink(0, -0.05, 0);
  const Eigen::Matrix3d body_linear = node_trs(scene.model.nodes[0]).topLeftCorner<3, 3>();
  double largest = 0;
  for (int v = 0; v < 8; ++v) largest = std::max(largest, part_delta(2, 2).row(v).norm());
  EXPECT_NEAR(largest, (body_linear * blink).norm(), 1e-7);
}

TEST(GltfScene, SkinnedMeshIsReadInBindSpace) {
  const std::string dir = test::make_temp_dir("gltf-scene-skin");
  SceneBuilder b;
  const int mesh = b.add_cube_mesh("Skinned", {0, 0, 0});
  const int node = b.add_node("Skinned", mesh, {10, 0, 0}, {}, {3, 3, 3});
  const int joint = b.add_node("Joint", -1);
  b.add_root(node);
  b.add_root(joint);
  tinygltf::Skin skin;
  skin.joints = {joint};
  b.model.skins.push_back(skin);
  b.model.nodes[node].skin = 0;
  const Document doc = load_document(b.write(dir + "/skin.gltf"));
  EXPECT_EQ(doc.rest.colwise().minCoeff(), Eigen::RowVector3d(0, 0, 0));
  EXPECT_EQ(doc.rest.colwise().maxCoeff(), Eigen::RowVector3d(1, 1, 1));
}

// ---- hostile node graphs: exit 1, one line naming the file, nothing written ----

struct Hostile {
  const char* name;
  void (*spoil)(SceneBuilder&);
  const char* fragment;
};

const Hostile kHostile[] = {
    {"cycle", [](SceneBuilder& b) { b.add_child(1, 0); }, "cycle"},
    {"two_parents", [](SceneBuilder& b) { b.add_child(3, 1); }, "appears twice"},
    {"root_is_child", [](SceneBuilder& b) { b.add_root(1); }, "appears twice"},
    {"zero_scale", [](SceneBuilder& b) { b.model.nodes[3].scale = {1, 0, 1}; }, "singular"},
    {"infinite", [](SceneBuilder& b) {
       b.model.nodes[0].scale = {1e300, 1e300, 1e300};
       b.model.nodes[1].scale = {1e300, 1e300, 1e300};
     }, "non-finite"},
    {"missing_child", [](SceneBuilder& b) { b.add_child(3, 17); }, "missing child node 17"},
    {"missing_root", [](SceneBuilder& b) { b.add_root(9); }, "missing node 9"},
    {"missing_mesh", [](SceneBuilder& b) { b.model.nodes[3].mesh = 5; }, "missing mesh 5"},
};

TEST(GltfScene, HostileGraphsFailWithOneLineAndWriteNothing) {
  const std::string dir = test::make_temp_dir("gltf-scene-hostile");
  for (const Hostile& h : kHostile) {
    SCOPED_TRACE(h.name);
    SceneBuilder b = test::character_scene();
    h.spoil(b);
    const std::string path = b.write(dir + "/" + h.name + ".gltf");
    const std::string out = dir + "/" + h.name + "_out.glb";
    const test::CommandResult r = test::run_cli("bandage --mesh " + test::quoted(path) + " -o " +
                                                test::quoted(out) + " --select all");
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(r.err.rfind("sculptkit-cli: error: " + path + ": ", 0), 0u) << r.err;
    EXPECT_EQ(test::count_lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(h.fragment), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  for (const std::string& name : test::folder_listing(dir))
    EXPECT_EQ(name.find("_out"), std::string::npos) << name;  // no temporary either
}

}  // namespace
}  // namespace sk
