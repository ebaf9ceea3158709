// glTF node animations sampled at a time (LINEAR with quaternion slerp, STEP, CUBICSPLINE, per
// the glTF 2.0 spec) and the node hierarchy evaluated to world matrices.
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <tiny_gltf.h>

namespace sk {

// A node's local transform: translation · rotation · scale, or a fixed matrix (not animatable).
struct NodeTransform {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  bool has_matrix = false;
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();

  Eigen::Matrix4d local() const;
};

// The whole scene at one time: every node's local transform and morph weights (empty: the mesh's).
struct ScenePose {
  std::vector<NodeTransform> nodes;
  std::vector<std::vector<double>> weights;  // per node
};

// Index of the animation with this name (unnamed ones are "animation N"), or −1.
int find_animation(const tinygltf::Model& model, const std::string& name);

// Name of animation `a` as find_animation matches it.
std::string animation_name(const tinygltf::Model& model, int a);

// First and last key time over all samplers of animation `a` (seconds).
std::pair<double, double> animation_range(const tinygltf::Model& model, int a, const std::string& path);

// Inputs: model, animation index (−1: none), time in seconds, path for messages. Output: the
// file's node transforms with the animated channels replaced by their values at `time` (clamped
// to each sampler's keys, as the spec says). Throws sk::Error(path, …) on malformed samplers.
ScenePose sample_scene(const tinygltf::Model& model, int animation, double time, const std::string& path);

// Inputs: model whose nodes form a forest (read_gltf checks it), the scene's node transforms.
// Output: per node, its world matrix (parents' local matrices composed down to it).
std::vector<Eigen::Matrix4d> world_matrices(const tinygltf::Model& model, const ScenePose& pose);

}  // namespace sk
