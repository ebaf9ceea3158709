// `--parts` and the default scope of bandage and relax on a character scene: a selection that
// grazes parts without the sculpt leaves them as they were in the file (checked on the written
// glTF's JSON and accessors), `--parts` widens or narrows it, and unknown names are one line.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "core/io/document_parts.h"
#include "core/io/gltf/accessor.h"
#include "core/io/io.h"
#include "tests/io/gltf/scene_fixture.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

using json = nlohmann::json;

struct Scene {
  std::string dir, path;
  std::vector<Part> parts;
  int vertex(const std::string& node, int k) const {
    for (const Part& p : parts)
      if (p.node == node) return p.first_vertex + k;
    ADD_FAILURE() << "no part " << node;
    return 0;
  }
};

// The scene fixture's character (nodes BodyNode, EyeL, EyeR sharing mesh Eye, HatNode), written
// as .gltf; `hat_node` renames the hat's node.
Scene write_scene(const std::string& name, const std::string& hat_node = "HatNode") {
  test::SceneBuilder b = test::character_scene();
  b.model.nodes[3].name = hat_node;
  Scene s;
  s.dir = test::make_temp_dir(name);
  s.path = b.write(s.dir + "/scene.gltf");
  s.parts = document_parts(load_document(s.path));
  return s;
}

std::string write_selection(const Scene& s, const std::vector<int>& vertices) {
  std::string text;
  for (int v : vertices) text += std::to_string(v) + "\n";
  return test::write_file(s.dir + "/selection.txt", text);
}

// A bandage of the scene's smile; what it writes passes the validator.
test::CommandResult bandage(const Scene& s, const std::string& selection, const std::string& extra) {
  const std::string out = s.dir + "/out.gltf";
  const test::CommandResult r =
      test::run_cli("bandage --mesh " + s.path + " -o " + out + " --sculpt smile --select file:" + selection + " " + extra);
  if (r.exit_code == 0) test::expect_valid_gltf(out, s.path);
  return r;
}

json read_json(const std::string& path) { return json::parse(std::ifstream(path)); }

const json& mesh_named(const json& gltf, const std::string& name) {
  for (const json& m : gltf["meshes"])
    if (m["name"] == name) return m;
  throw std::runtime_error("no mesh " + name);
}

// The mesh's extras.targetNames as a set (none when absent or null).
std::set<std::string> target_names(const json& mesh) {
  std::set<std::string> names;
  if (mesh.contains("extras") && mesh["extras"].contains("targetNames") && mesh["extras"]["targetNames"].is_array())
    for (const json& name : mesh["extras"]["targetNames"]) names.insert(name.get<std::string>());
  return names;
}

tinygltf::Model read_model(const std::string& path) {
  tinygltf::Model model;
  std::string err, warn;
  EXPECT_TRUE(tinygltf::TinyGLTF().LoadASCIIFromFile(&model, &err, &warn, path)) << err;
  return model;
}

// The POSITION values of the mesh's first primitive, then of each of its targets.
std::vector<std::vector<double>> mesh_values(const std::string& path, const std::string& mesh) {
  const tinygltf::Model model = read_model(path);
  std::vector<std::vector<double>> values;
  for (const tinygltf::Mesh& m : model.meshes) {
    if (m.name != mesh) continue;
    const tinygltf::Primitive& prim = m.primitives.at(0);
    values.push_back(read_accessor(model, prim.attributes.at("POSITION"), path).values);
    for (const auto& target : prim.targets) values.push_back(read_accessor(model, target.at("POSITION"), path).values);
  }
  return values;
}

TEST(CliParts, ASelectionGrazingTheEyesEditsOnlyTheBody) {
  const Scene s = write_scene("cli-parts-default");
  const std::string sel = write_selection(s, {s.vertex("BodyNode", 4), s.vertex("BodyNode", 5),
                                              s.vertex("EyeL", 1), s.vertex("EyeR", 2)});
  const auto r = bandage(s, sel, "");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ignored 2 selected vertices on EyeL (1), EyeR (1)"), std::string::npos) << r.out;
  EXPECT_EQ(r.err, "");  // no warning about the shared eye mesh
  const std::string out = s.dir + "/out.gltf";
  const json in_json = read_json(s.path), out_json = read_json(out);
  for (const char* mesh : {"Eye", "Hat"}) {
    EXPECT_EQ(target_names(mesh_named(out_json, mesh)), target_names(mesh_named(in_json, mesh))) << mesh;
    EXPECT_EQ(mesh_named(out_json, mesh)["primitives"][0].value("targets", json()).size(),
              mesh_named(in_json, mesh)["primitives"][0].value("targets", json()).size());
    EXPECT_EQ(mesh_values(out, mesh), mesh_values(s.path, mesh)) << mesh;
  }
  EXPECT_NE(mesh_values(out, "Body"), mesh_values(s.path, "Body"));  // the body was bandaged
}

TEST(CliParts, PartsListingAMeshWithoutTheSculptGivesItTheTarget) {
  const Scene s = write_scene("cli-parts-widen");
  const std::string sel = write_selection(s, {s.vertex("BodyNode", 4), s.vertex("EyeL", 1)});
  const auto r = bandage(s, sel, "--parts BodyNode,EyeL");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("ignored"), std::string::npos) << r.out;
  const json eye = mesh_named(read_json(s.dir + "/out.gltf"), "Eye");
  EXPECT_EQ(target_names(eye), (std::set<std::string>{"blink", "smile"}));

  const auto narrow = bandage(s, sel, "--parts HatNode");
  ASSERT_EQ(narrow.exit_code, 0) << narrow.err;
  EXPECT_NE(narrow.out.find("ignored 2 selected vertices on BodyNode (1), EyeL (1) (not in --parts)"),
            std::string::npos)
      << narrow.out;
}

TEST(CliParts, AnUnknownPartIsOneLineListingTheParts) {
  const Scene s = write_scene("cli-parts-unknown");
  const auto r = bandage(s, write_selection(s, {s.vertex("BodyNode", 4)}), "--parts BodyNode,Nose");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(test::count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(s.path + ": has no part 'Nose'; its parts are BodyNode (mesh:Body), EyeL (mesh:Eye), "
                                "EyeR (mesh:Eye), HatNode (mesh:Hat)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::ifstream(s.dir + "/out.gltf").good());
}

TEST(CliParts, ANodeNamedLikeAMeshIsTheNodeUnlessPrefixed) {
  const Scene s = write_scene("cli-parts-same-name", "Eye");  // node "Eye" shows mesh Hat
  const std::string sel = write_selection(s, {s.vertex("EyeL", 1), s.vertex("Eye", 1)});
  const auto node = bandage(s, sel, "--parts Eye");
  ASSERT_EQ(node.exit_code, 0) << node.err;
  EXPECT_NE(node.out.find("ignored 1 selected vertex on EyeL (1)"), std::string::npos) << node.out;
  const auto mesh = bandage(s, sel, "--parts mesh:Eye");
  ASSERT_EQ(mesh.exit_code, 0) << mesh.err;
  EXPECT_NE(mesh.out.find("ignored 1 selected vertex on Eye (1)"), std::string::npos) << mesh.out;
}

TEST(CliParts, RelaxKeepsToTheSculptsPartsToo) {
  const Scene s = write_scene("cli-parts-relax");
  const std::string sel = write_selection(s, {s.vertex("BodyNode", 4), s.vertex("HatNode", 2)});
  const auto r = test::run_cli("relax --rest " + s.path + " --mesh " + s.path + " -o " + s.dir +
                               "/relaxed.gltf --sculpt smile --free-border --select file:" + sel);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ignored 1 selected vertex on HatNode (1)"), std::string::npos) << r.out;
  test::expect_valid_gltf(s.dir + "/relaxed.gltf", s.path);
  EXPECT_EQ(mesh_values(s.dir + "/relaxed.gltf", "Hat"), mesh_values(s.path, "Hat"));
}

}  // namespace
}  // namespace sk
