// Placing a glTF scene's meshes in world space: node transforms composed down the node tree,
// after the tree itself is checked (no cycles, one parent per node, indices in range).
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>
#include <tiny_gltf.h>

namespace sk {

// A node showing a mesh, with the matrix that takes the mesh's vertices to world space.
struct MeshInstance {
  int node = -1;  // −1: the file has no scene, the mesh sits at the origin
  int mesh = -1;
  Eigen::Matrix4d world = Eigen::Matrix4d::Identity();
};

// A node's own transform: `matrix` (column-major) if given, else translation · rotation · scale.
// Throws sk::Error(path, …) for arrays of the wrong length.
Eigen::Matrix4d node_local_matrix(const tinygltf::Node& node, int index, const std::string& path);

// Inputs: model, path for messages. Output: every node with a mesh reached from the scene
// (`scene`, else scene 0), depth first in children order, with its world matrix; a skinned mesh
// gets the identity (its bind space: glTF ignores the node transform of a skinned mesh). Without
// scenes, every mesh once at the origin. Throws sk::Error(path, …) on a node cycle, a node with
// two parents, an out-of-range node or mesh index, or a singular or non-finite world matrix on a
// mesh node.
std::vector<MeshInstance> scene_instances(const tinygltf::Model& model, const std::string& path);

}  // namespace sk
