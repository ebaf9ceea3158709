#include "core/rig/animation.h"

#include <algorithm>
#include <cmath>

#include "core/base/error.h"
#include "core/io/gltf/accessor.h"
#include "core/io/gltf/scene.h"

namespace sk {
namespace {

NodeTransform file_transform(const tinygltf::Node& node, int index, const std::string& path) {
  NodeTransform t;
  if (!node.matrix.empty()) {
    t.has_matrix = true;
    t.matrix = node_local_matrix(node, index, path);
    return t;
  }
  node_local_matrix(node, index, path);  // checks the array lengths
  if (!node.translation.empty()) t.translation = {node.translation[0], node.translation[1], node.translation[2]};
  if (!node.rotation.empty())
    t.rotation = Eigen::Quaterniond(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]).normalized();
  if (!node.scale.empty()) t.scale = {node.scale[0], node.scale[1], node.scale[2]};
  return t;
}

// One sampler's keys: times and `width` numbers per key (×3 for CUBICSPLINE: in, value, out).
struct Keys {
  std::vector<double> times;
  std::vector<double> values;
  int width = 0;
  bool cubic = false, step = false;
};

Keys read_keys(const tinygltf::Model& model, const tinygltf::AnimationSampler& sampler,
               const std::string& where) {
  Keys keys;
  keys.times = read_accessor(model, sampler.input, where).values;
  const AccessorValues out = read_accessor(model, sampler.output, where);
  keys.values = out.values;
  keys.cubic = sampler.interpolation == "CUBICSPLINE";
  keys.step = sampler.interpolation == "STEP";
  if (!keys.cubic && !keys.step && sampler.interpolation != "LINEAR" && !sampler.interpolation.empty())
    throw Error(where, "unknown interpolation '" + sampler.interpolation + "'");
  const size_t per_key = keys.times.size() * (keys.cubic ? 3 : 1);
  if (keys.times.empty() || keys.values.empty() || keys.values.size() % per_key != 0)
    throw Error(where, "sampler output does not hold whole keys for its " +
                           std::to_string(keys.times.size()) + " input times");
  keys.width = static_cast<int>(keys.values.size() / per_key);
  for (size_t k = 0; k + 1 < keys.times.size(); ++k)
    if (!(keys.times[k] < keys.times[k + 1])) throw Error(where, "sampler input times are not increasing");
  return keys;
}

// Value number c of key k (the value itself, or its in/out tangent for CUBICSPLINE: part 0/2).
double key_value(const Keys& keys, size_t k, int part, int c) {
  const size_t stride = static_cast<size_t>(keys.width) * (keys.cubic ? 3 : 1);
  return keys.values[k * stride + static_cast<size_t>((keys.cubic ? part : 0) * keys.width + c)];
}

// The sampled value at `time`; rotations (`quaternion`) slerped or normalized.
std::vector<double> sample(const Keys& keys, double time, bool quaternion) {
  std::vector<double> v(static_cast<size_t>(keys.width));
  const size_t last = keys.times.size() - 1;
  const auto upper = std::upper_bound(keys.times.begin(), keys.times.end(), time);
  if (upper == keys.times.begin() || upper == keys.times.end() || keys.step) {
    const size_t k = upper == keys.times.begin() ? 0 : upper == keys.times.end() ? last
                                                                                  : static_cast<size_t>(upper - keys.times.begin()) - 1;
    for (int c = 0; c < keys.width; ++c) v[c] = key_value(keys, k, 1, c);
    return v;
  }
  const size_t k = static_cast<size_t>(upper - keys.times.begin()) - 1;
  const double dt = keys.times[k + 1] - keys.times[k], u = (time - keys.times[k]) / dt;
  if (keys.cubic) {
    const double u2 = u * u, u3 = u2 * u;
    for (int c = 0; c < keys.width; ++c)
      v[c] = (2 * u3 - 3 * u2 + 1) * key_value(keys, k, 1, c) + (u3 - 2 * u2 + u) * dt * key_value(keys, k, 2, c) +
             (-2 * u3 + 3 * u2) * key_value(keys, k + 1, 1, c) + (u3 - u2) * dt * key_value(keys, k + 1, 0, c);
  } else if (quaternion) {
    const Eigen::Quaterniond a(key_value(keys, k, 1, 3), key_value(keys, k, 1, 0), key_value(keys, k, 1, 1),
                               key_value(keys, k, 1, 2));
    const Eigen::Quaterniond b(key_value(keys, k + 1, 1, 3), key_value(keys, k + 1, 1, 0),
                               key_value(keys, k + 1, 1, 1), key_value(keys, k + 1, 1, 2));
    const Eigen::Quaterniond q = a.normalized().slerp(u, b.normalized());
    v = {q.x(), q.y(), q.z(), q.w()};
  } else {
    for (int c = 0; c < keys.width; ++c)
      v[c] = (1 - u) * key_value(keys, k, 1, c) + u * key_value(keys, k + 1, 1, c);
  }
  return v;
}

std::string channel_label(const tinygltf::Model& model, int a, size_t c) {
  return "animation '" + animation_name(model, a) + "' channel " + std::to_string(c);
}

void apply_channel(const tinygltf::Model& model, int a, size_t c, double time, ScenePose& pose,
                   const std::string& path) {
  const tinygltf::Animation& animation = model.animations[a];
  const tinygltf::AnimationChannel& channel = animation.channels[c];
  const std::string where = path + ": " + channel_label(model, a, c);
  const int node = channel.target_node;
  if (node < 0 || node >= static_cast<int>(model.nodes.size()))
    throw Error(where, "targets missing node " + std::to_string(node));
  if (channel.sampler < 0 || channel.sampler >= static_cast<int>(animation.samplers.size()))
    throw Error(where, "refers to missing sampler " + std::to_string(channel.sampler));
  const Keys keys = read_keys(model, animation.samplers[channel.sampler], where);
  const std::string& target = channel.target_path;
  const int expected = target == "rotation" ? 4 : target == "weights" ? keys.width : 3;
  if (keys.width != expected || (target != "translation" && target != "rotation" && target != "scale" && target != "weights"))
    throw Error(where, "has " + std::to_string(keys.width) + " numbers per key for path '" + target + "'");
  const std::vector<double> v = sample(keys, time, target == "rotation");
  NodeTransform& t = pose.nodes[node];
  if (target == "translation") t.translation = {v[0], v[1], v[2]};
  if (target == "scale") t.scale = {v[0], v[1], v[2]};
  if (target == "rotation") t.rotation = Eigen::Quaterniond(v[3], v[0], v[1], v[2]).normalized();
  if (target == "weights") pose.weights[node] = v;
}

}  // namespace

Eigen::Matrix4d NodeTransform::local() const {
  if (has_matrix) return matrix;
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = rotation.toRotationMatrix() * scale.asDiagonal();
  m.topRightCorner<3, 1>() = translation;
  return m;
}

std::string animation_name(const tinygltf::Model& model, int a) {
  const std::string& name = model.animations[a].name;
  return name.empty() ? "animation " + std::to_string(a) : name;
}

int find_animation(const tinygltf::Model& model, const std::string& name) {
  for (int a = 0; a < static_cast<int>(model.animations.size()); ++a)
    if (animation_name(model, a) == name) return a;
  return -1;
}

std::pair<double, double> animation_range(const tinygltf::Model& model, int a, const std::string& path) {
  double first = INFINITY, last = -INFINITY;
  for (const tinygltf::AnimationSampler& sampler : model.animations[a].samplers) {
    const std::vector<double> times = read_accessor(model, sampler.input, path).values;
    if (times.empty()) continue;
    first = std::min(first, times.front());
    last = std::max(last, times.back());
  }
  if (first > last) throw Error(path, "animation '" + animation_name(model, a) + "' has no keys");
  return {first, last};
}

ScenePose sample_scene(const tinygltf::Model& model, int animation, double time, const std::string& path) {
  ScenePose pose;
  for (size_t n = 0; n < model.nodes.size(); ++n) {
    pose.nodes.push_back(file_transform(model.nodes[n], static_cast<int>(n), path));
    pose.weights.push_back(model.nodes[n].weights);
  }
  if (animation < 0) return pose;
  for (size_t c = 0; c < model.animations[animation].channels.size(); ++c)
    apply_channel(model, animation, c, time, pose, path);
  return pose;
}

std::vector<Eigen::Matrix4d> world_matrices(const tinygltf::Model& model, const ScenePose& pose) {
  const size_t n = model.nodes.size();
  std::vector<int> parent(n, -1);
  for (size_t i = 0; i < n; ++i)
    for (int child : model.nodes[i].children)
      if (child >= 0 && static_cast<size_t>(child) < n) parent[static_cast<size_t>(child)] = static_cast<int>(i);
  std::vector<Eigen::Matrix4d> world(n);
  std::vector<char> done(n, 0);
  std::vector<int> chain;
  for (size_t start = 0; start < n; ++start) {
    chain.clear();
    for (int v = static_cast<int>(start); v >= 0 && !done[v]; v = parent[v]) chain.push_back(v);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const int p = parent[*it];
      world[*it] = p < 0 ? pose.nodes[*it].local() : Eigen::Matrix4d(world[p] * pose.nodes[*it].local());
      done[*it] = 1;
    }
  }
  return world;
}

}  // namespace sk
