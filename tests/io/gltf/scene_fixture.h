// Small glTF scenes built in code for the scene-graph tests: closed cube meshes with optional
// morph targets, nodes with TRS transforms, written as .gltf with an embedded buffer.
#pragma once
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace sk::test {

// The 8 corners of the cube [0,1]^3 offset by `origin`, and its 12 outward triangles.
inline std::vector<Eigen::Vector3f> cube_corners(const Eigen::Vector3f& origin) {
  std::vector<Eigen::Vector3f> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back(origin + Eigen::Vector3f(float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1)));
  return corners;
}

inline const std::vector<uint32_t>& cube_triangles() {
  static const std::vector<uint32_t> triangles = {0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4,
                                                 2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
  return triangles;
}

struct NamedDeltas {
  std::string name;
  std::vector<Eigen::Vector3f> deltas;  // per cube corner
};

struct SceneBuilder {
  tinygltf::Model model;

  SceneBuilder() {
    model.asset.version = "2.0";
    model.buffers.emplace_back();
    model.scenes.emplace_back();
    model.defaultScene = 0;
  }

  int add_data(const void* data, size_t bytes) {
    auto& out = model.buffers[0].data;
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = out.size();
    view.byteLength = bytes;
    const auto* p = static_cast<const unsigned char*>(data);
    out.insert(out.end(), p, p + bytes);
    model.bufferViews.push_back(view);
    return static_cast<int>(model.bufferViews.size()) - 1;
  }

  int add_vec3(const std::vector<Eigen::Vector3f>& v, const std::string& name = "") {
    tinygltf::Accessor a;
    a.bufferView = add_data(v.data(), v.size() * 12);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = TINYGLTF_TYPE_VEC3;
    a.count = v.size();
    a.name = name;
    a.minValues = {1e30, 1e30, 1e30};
    a.maxValues = {-1e30, -1e30, -1e30};
    for (const auto& p : v)
      for (int c = 0; c < 3; ++c) {
        a.minValues[c] = std::min<double>(a.minValues[c], p[c]);
        a.maxValues[c] = std::max<double>(a.maxValues[c], p[c]);
      }
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size()) - 1;
  }

  // A cube mesh (one primitive) with the given morph targets; names also in extras.targetNames.
  int add_cube_mesh(const std::string& name, const Eigen::Vector3f& origin,
                    const std::vector<NamedDeltas>& targets = {}) {
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.attributes["POSITION"] = add_vec3(cube_corners(origin));
    tinygltf::Accessor index;
    index.bufferView = add_data(cube_triangles().data(), cube_triangles().size() * 4);
    index.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    index.type = TINYGLTF_TYPE_SCALAR;
    index.count = cube_triangles().size();
    model.accessors.push_back(index);
    prim.indices = static_cast<int>(model.accessors.size()) - 1;
    tinygltf::Value::Array names;
    for (const NamedDeltas& t : targets) {
      prim.targets.push_back({{"POSITION", add_vec3(t.deltas, t.name)}});
      names.emplace_back(t.name);
    }
    tinygltf::Mesh mesh;
    mesh.name = name;
    mesh.primitives.push_back(prim);
    if (!targets.empty()) {
      tinygltf::Value::Object extras;
      extras["targetNames"] = tinygltf::Value(names);
      mesh.extras = tinygltf::Value(extras);
      mesh.weights.assign(targets.size(), 0.0);
    }
    model.meshes.push_back(mesh);
    return static_cast<int>(model.meshes.size()) - 1;
  }

  int add_node(const std::string& name, int mesh, std::vector<double> translation = {},
               std::vector<double> rotation = {}, std::vector<double> scale = {}) {
    tinygltf::Node node;
    node.name = name;
    node.mesh = mesh;
    node.translation = std::move(translation);
    node.rotation = std::move(rotation);
    node.scale = std::move(scale);
    model.nodes.push_back(node);
    return static_cast<int>(model.nodes.size()) - 1;
  }

  void add_root(int node) { model.scenes[0].nodes.push_back(node); }
  void add_child(int parent, int child) { model.nodes[parent].children.push_back(child); }

  std::string write(const std::string& path) const {
    tinygltf::TinyGLTF writer;
    std::ostringstream out;
    EXPECT_TRUE(writer.WriteGltfSceneToStream(&model, out, true, false));
    std::ofstream(path) << out.str();
    return path;
  }
};

// The character of the scene tests: a body (target "smile" moving its top corners, target
// "frown" moving corner 0) under a rotated, non-uniformly scaled root; two eyes sharing one mesh
// (one rotated, one mirrored by a negative scale) as children of the body; a hat without
// targets, translated. Nodes: 0 body, 1 left eye, 2 right eye, 3 hat.
inline SceneBuilder character_scene() {
  SceneBuilder b;
  std::vector<Eigen::Vector3f> smile(8, Eigen::Vector3f::Zero()), frown(8, Eigen::Vector3f::Zero());
  for (int i = 4; i < 8; ++i) smile[i] = Eigen::Vector3f(0.1f, 0.2f, 0.05f);
  frown[0] = Eigen::Vector3f(-0.3f, 0, 0);
  const int body = b.add_cube_mesh("Body", {0, 0, 0}, {{"smile", smile}, {"frown", frown}});
  std::vector<Eigen::Vector3f> blink(8, Eigen::Vector3f::Zero());
  blink[7] = Eigen::Vector3f(0, -0.25f, 0);
  const int eye = b.add_cube_mesh("Eye", {-0.5f, -0.5f, -0.5f}, {{"blink", blink}});
  const int hat = b.add_cube_mesh("Hat", {0, 0, 0});
  const double s = std::sqrt(0.5);
  const int n_body = b.add_node("BodyNode", body, {1, 2, 3}, {0, 0, s, s}, {2, 1, 0.5});
  const int n_eye_l = b.add_node("EyeL", eye, {0.25, 1.5, 0.5}, {s, 0, 0, s}, {0.2, 0.2, 0.2});
  const int n_eye_r = b.add_node("EyeR", eye, {0.75, 1.5, 0.5}, {}, {-0.2, 0.2, 0.2});
  const int n_hat = b.add_node("HatNode", hat, {0, 0, 4}, {}, {1, 1, 3});
  b.add_root(n_body);
  b.add_root(n_hat);
  b.add_child(n_body, n_eye_l);
  b.add_child(n_body, n_eye_r);
  return b;
}

}  // namespace sk::test
