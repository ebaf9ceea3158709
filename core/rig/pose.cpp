#include "core/rig/pose.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/base/error.h"
#include "core/io/gltf/source.h"

namespace sk {
namespace {

// Morph weight of every document sculpt on every part: the node's (animated) weights, else the
// mesh's defaults, matched to sculpts through the mesh's target names.
std::vector<std::vector<double>> part_weights(const Document& doc, const ScenePose& scene) {
  const GltfSource& source = *doc.gltf;
  std::vector<std::vector<double>> weights(doc.sculpts.size(), std::vector<double>(source.parts.size(), 0.0));
  for (size_t p = 0; p < source.parts.size(); ++p) {
    const GltfPart& part = source.parts[p];
    const std::vector<double>& node_weights = part.node >= 0 ? scene.weights[part.node] : std::vector<double>{};
    const std::vector<double>& w = node_weights.empty() ? source.model.meshes[part.mesh].weights : node_weights;
    const std::vector<std::string>& names = source.target_names[part.mesh];
    for (size_t k = 0; k < names.size() && k < w.size(); ++k) {
      const int s = doc.find_sculpt(names[k]);
      if (s >= 0) weights[s][p] = w[k];
    }
  }
  return weights;
}

}  // namespace

PoseSpec parse_pose_spec(const std::string& text) {
  if (text == "bind") return {};
  const size_t at = text.rfind('@');
  if (at == std::string::npos || at == 0)
    throw Error("--pose", "'" + text + "' is not NAME@SECONDS or bind");
  PoseSpec spec{text.substr(0, at), 0};
  const char* begin = text.data() + at + 1;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, spec.time);
  if (ec != std::errc() || ptr != end || !std::isfinite(spec.time))
    throw Error("--pose", "'" + text.substr(at + 1) + "' is not a time in seconds");
  return spec;
}

std::string pose_label(const PoseSpec& spec) {
  if (spec.animation.empty()) return "bind";
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, spec.time);
  return spec.animation + "@" + std::string(buffer, end);
}

std::vector<AnimationInfo> document_animations(const Document& doc) {
  std::vector<AnimationInfo> out;
  if (!doc.gltf) return out;
  const tinygltf::Model& model = doc.gltf->model;
  for (int a = 0; a < static_cast<int>(model.animations.size()); ++a) {
    const auto [first, last] = animation_range(model, a, doc.path);
    out.push_back({animation_name(model, a), first, last});
  }
  return out;
}

Pose evaluate_pose(const Document& doc, const Rig& rig, const PoseSpec& spec) {
  const tinygltf::Model& model = doc.gltf->model;
  Pose pose;
  pose.spec = spec;
  int animation = -1;
  if (!spec.animation.empty()) {
    animation = find_animation(model, spec.animation);
    if (animation < 0) {
      std::string known;
      for (int a = 0; a < static_cast<int>(model.animations.size()); ++a)
        known += (a ? ", '" : "'") + animation_name(model, a) + "'";
      throw Error(doc.path, "has no animation named '" + spec.animation + "' (it has " +
                                (known.empty() ? std::string("none") : known) + ")");
    }
    const auto [first, last] = animation_range(model, animation, doc.path);
    if (spec.time < first || spec.time > last)
      throw Error(doc.path, "time " + std::to_string(spec.time) + " s is outside animation '" + spec.animation +
                                "' (" + std::to_string(first) + " to " + std::to_string(last) + " s)");
  }
  pose.scene = sample_scene(model, animation, spec.time, doc.path);
  const std::vector<Eigen::Matrix4d> world = world_matrices(model, pose.scene);
  for (const Rig::Transform& t : rig.transforms)
    pose.skinning.push_back(animation < 0 || t.node < 0 ? Eigen::Matrix4d::Identity()
                                                        : Eigen::Matrix4d(world[t.node] * t.offset));
  pose.weights = part_weights(doc, pose.scene);
  return pose;
}

void set_shape_weight(const Document& doc, Pose& pose, const std::string& name, double weight) {
  const int s = doc.find_sculpt(name);
  if (s < 0) throw Error(doc.path, "has no sculpt named '" + name + "' to weight");
  std::fill(pose.weights[s].begin(), pose.weights[s].end(), weight);
}

Positions morphed_shape(const Document& doc, const Pose& pose) {
  Positions shape = doc.rest;
  const GltfSource& source = *doc.gltf;
  for (size_t s = 0; s < doc.sculpts.size(); ++s) {
    const auto& weights = pose.weights[s];
    if (std::all_of(weights.begin(), weights.end(), [](double w) { return w == 0; })) continue;
    const Positions sculpt = doc.sculpt_positions(static_cast<int>(s));
    for (size_t p = 0; p < source.parts.size(); ++p) {
      const double w = weights[p];
      if (w == 0) continue;
      const GltfPart& part = source.parts[p];
      const auto rows = [&](const Positions& x) { return x.middleRows(part.first_vertex, part.vertex_count); };
      shape.middleRows(part.first_vertex, part.vertex_count) += w * (rows(sculpt) - rows(doc.rest));
    }
  }
  return shape;
}

std::vector<BlendedMatrix> pose_blends(const Rig& rig, const Pose& pose) {
  if (!pose.spec.animation.empty()) return blended_matrices(rig, pose.skinning);
  return std::vector<BlendedMatrix>(rig.first.size() - 1, {Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()});
}

Positions posed_positions(const Document& doc, const Rig& rig, const Pose& pose) {
  const Positions shape = morphed_shape(doc, pose);
  return pose.spec.animation.empty() ? shape : skin_positions(rig, pose.skinning, shape);
}

}  // namespace sk
