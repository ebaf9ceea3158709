#include "core/io/gltf/scene.h"

#include <Eigen/Geometry>
#include <cmath>

#include "core/base/error.h"

namespace sk {
namespace {

std::string node_label(const tinygltf::Model& model, int node) {
  const std::string& name = model.nodes[node].name;
  return "node " + std::to_string(node) + (name.empty() ? "" : " ('" + name + "')");
}

// Parent of every node (−1 for roots); throws on a missing child or a second parent.
std::vector<int> node_parents(const tinygltf::Model& model, const std::string& path) {
  const int n = static_cast<int>(model.nodes.size());
  std::vector<int> parent(model.nodes.size(), -1);
  for (int i = 0; i < n; ++i)
    for (int child : model.nodes[i].children) {
      if (child < 0 || child >= n)
        throw Error(path, node_label(model, i) + " refers to missing child node " + std::to_string(child));
      if (parent[child] >= 0)
        throw Error(path, node_label(model, child) + " appears twice in the scene graph: it is a child of node " +
                              std::to_string(parent[child]) + " and of node " + std::to_string(i));
      parent[child] = i;
    }
  return parent;
}

// With one parent per node, a cycle is an ancestor chain that comes back to itself.
void check_no_cycles(const tinygltf::Model& model, const std::vector<int>& parent,
                     const std::string& path) {
  enum : char { unseen, on_chain, done };
  std::vector<char> state(parent.size(), unseen);
  std::vector<int> chain;
  for (size_t start = 0; start < parent.size(); ++start) {
    chain.clear();
    int node = static_cast<int>(start);
    for (; node >= 0 && state[node] == unseen; node = parent[node]) {
      state[node] = on_chain;
      chain.push_back(node);
    }
    if (node >= 0 && state[node] == on_chain)
      throw Error(path, node_label(model, node) +
                            " appears twice in the scene graph: its children lead back to it (a cycle)");
    for (int c : chain) state[c] = done;
  }
}

bool finite(const Eigen::Matrix4d& m) { return m.allFinite(); }

// A world matrix the document can be mapped back from: finite, with an invertible linear part.
void check_invertible(const tinygltf::Model& model, int node, const Eigen::Matrix4d& world,
                      const std::string& path) {
  if (!finite(world)) throw Error(path, node_label(model, node) + " has a non-finite world matrix");
  const Eigen::Matrix3d linear = world.topLeftCorner<3, 3>();
  const double scale = linear.cwiseAbs().maxCoeff();  // determinant of the unit-sized matrix
  if (!(scale > 0) || !(std::abs((linear / scale).determinant()) > 1e-12))
    throw Error(path, node_label(model, node) + " has a singular world matrix (a zero scale?)");
}

std::vector<MeshInstance> meshes_at_origin(const tinygltf::Model& model) {
  std::vector<MeshInstance> instances;
  for (size_t m = 0; m < model.meshes.size(); ++m) instances.push_back({-1, static_cast<int>(m), Eigen::Matrix4d::Identity()});
  return instances;
}

}  // namespace

Eigen::Matrix4d node_local_matrix(const tinygltf::Node& node, int index, const std::string& path) {
  const std::string what = "node " + std::to_string(index) + ": ";
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16) throw Error(path, what + "matrix does not have 16 numbers");
    for (int k = 0; k < 16; ++k) m(k % 4, k / 4) = node.matrix[k];
    return m;
  }
  if (!node.translation.empty() && node.translation.size() != 3)
    throw Error(path, what + "translation does not have 3 numbers");
  if (!node.rotation.empty() && node.rotation.size() != 4)
    throw Error(path, what + "rotation does not have 4 numbers");
  if (!node.scale.empty() && node.scale.size() != 3) throw Error(path, what + "scale does not have 3 numbers");
  Eigen::Matrix3d linear = Eigen::Matrix3d::Identity();
  if (!node.rotation.empty()) {
    const Eigen::Quaterniond q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    const double norm = q.norm();
    // A zero quaternion has no rotation: it makes the matrix non-finite, refused on mesh nodes.
    linear = norm > 0 ? Eigen::Matrix3d(q.normalized().toRotationMatrix())
                      : Eigen::Matrix3d::Constant(std::nan(""));
  }
  if (!node.scale.empty())
    linear = linear * Eigen::Vector3d(node.scale[0], node.scale[1], node.scale[2]).asDiagonal();
  m.topLeftCorner<3, 3>() = linear;
  if (!node.translation.empty())
    m.topRightCorner<3, 1>() = Eigen::Vector3d(node.translation[0], node.translation[1], node.translation[2]);
  return m;
}

std::vector<MeshInstance> scene_instances(const tinygltf::Model& model, const std::string& path) {
  if (model.scenes.empty()) return meshes_at_origin(model);
  const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
  if (scene >= static_cast<int>(model.scenes.size()))
    throw Error(path, "default scene " + std::to_string(scene) + " does not exist");
  const std::vector<int> parent = node_parents(model, path);
  check_no_cycles(model, parent, path);

  std::vector<MeshInstance> instances;
  struct Pending {
    int node;
    Eigen::Matrix4d parent_world;
  };
  std::vector<Pending> stack;
  std::vector<char> is_root(model.nodes.size(), 0);
  const auto& roots = model.scenes[scene].nodes;
  for (auto r = roots.rbegin(); r != roots.rend(); ++r) {
    if (*r < 0 || *r >= static_cast<int>(model.nodes.size()))
      throw Error(path, "scene refers to missing node " + std::to_string(*r));
    if (is_root[*r] || parent[*r] >= 0)
      throw Error(path, node_label(model, *r) +
                            " appears twice in the scene graph (listed twice as a scene root, or a root that is also a child)");
    is_root[*r] = 1;
    stack.push_back({*r, Eigen::Matrix4d::Identity()});
  }
  // One parent per node and no cycles: every node below the roots is reached exactly once.
  while (!stack.empty()) {
    const Pending next = stack.back();
    stack.pop_back();
    const int node = next.node;
    const tinygltf::Node& n = model.nodes[node];
    const Eigen::Matrix4d world = next.parent_world * node_local_matrix(n, node, path);
    if (n.mesh < -1 || n.mesh >= static_cast<int>(model.meshes.size()))
      throw Error(path, node_label(model, node) + " refers to missing mesh " + std::to_string(n.mesh));
    if (n.mesh >= 0) {
      const bool skinned = n.skin >= 0;
      if (!skinned) check_invertible(model, node, world, path);
      instances.push_back({node, n.mesh, skinned ? Eigen::Matrix4d::Identity() : world});
    }
    for (auto c = n.children.rbegin(); c != n.children.rend(); ++c) stack.push_back({*c, world});
  }
  return instances;
}

}  // namespace sk
