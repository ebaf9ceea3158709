// Animation sampling against the glTF spec's formulas, computed independently here: LINEAR
// translations and slerped rotations, STEP, CUBICSPLINE Hermite segments, clamping outside the
// keys, and world matrices composed down the node tree.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/base/error.h"
#include "core/rig/animation.h"

namespace sk {
namespace {

// A model with a two-node chain and one animation whose samplers are given per channel.
struct ModelBuilder {
  tinygltf::Model model;

  ModelBuilder() {
    model.buffers.resize(1);
    model.nodes.resize(2);
    model.nodes[0].name = "parent";
    model.nodes[0].translation = {1, 2, 3};
    model.nodes[0].children = {1};
    model.nodes[1].name = "child";
    model.animations.resize(1);
    model.animations[0].name = "Move";
  }
  int add(const std::vector<float>& values, int type, int count) {
    auto& data = model.buffers[0].data;
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = values.size() * 4;
    data.resize(data.size() + view.byteLength);
    std::memcpy(data.data() + view.byteOffset, values.data(), view.byteLength);
    model.bufferViews.push_back(view);
    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(model.bufferViews.size()) - 1;
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    accessor.type = type;
    accessor.count = count;
    model.accessors.push_back(accessor);
    return static_cast<int>(model.accessors.size()) - 1;
  }
  void channel(int node, const std::string& path, const std::vector<float>& times, const std::vector<float>& values,
               const std::string& interpolation) {
    const int width = path == "rotation" ? 4 : 3;
    tinygltf::AnimationSampler sampler;
    sampler.input = add(times, TINYGLTF_TYPE_SCALAR, static_cast<int>(times.size()));
    sampler.output = add(values, width == 4 ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3,
                         static_cast<int>(values.size()) / width);
    sampler.interpolation = interpolation;
    auto& animation = model.animations[0];
    animation.samplers.push_back(sampler);
    tinygltf::AnimationChannel c;
    c.sampler = static_cast<int>(animation.samplers.size()) - 1;
    c.target_node = node;
    c.target_path = path;
    animation.channels.push_back(c);
  }
};

TEST(Animation, LinearTranslationAndClampingOutsideTheKeys) {
  ModelBuilder b;
  b.channel(1, "translation", {1, 3}, {0, 0, 0, 4, -2, 6}, "LINEAR");
  EXPECT_NEAR((sample_scene(b.model, 0, 1.5, "m").nodes[1].translation - Eigen::Vector3d(1, -0.5, 1.5)).norm(), 0, 1e-12);
  EXPECT_EQ(sample_scene(b.model, 0, 0.0, "m").nodes[1].translation, Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(sample_scene(b.model, 0, 9.0, "m").nodes[1].translation, Eigen::Vector3d(4, -2, 6));
  const auto [first, last] = animation_range(b.model, 0, "m");
  EXPECT_EQ(first, 1);
  EXPECT_EQ(last, 3);
}

TEST(Animation, LinearRotationIsSlerpAlongTheShortArc) {
  ModelBuilder b;
  const float s = static_cast<float>(std::sin(M_PI / 3)), c = static_cast<float>(std::cos(M_PI / 3));
  // 0° → 120° about z, the second key stored negated (same rotation): slerp takes the short arc.
  b.channel(1, "rotation", {0, 1}, {0, 0, 0, 1, 0, 0, -s, -c}, "LINEAR");
  const Eigen::Quaterniond q = sample_scene(b.model, 0, 0.25, "m").nodes[1].rotation;
  const Eigen::AngleAxisd expected(M_PI * 2 / 3 * 0.25, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(q.angularDistance(Eigen::Quaterniond(expected)), 0, 1e-6);
}

TEST(Animation, StepHoldsTheKeyBefore) {
  ModelBuilder b;
  b.channel(0, "scale", {0, 1, 2}, {1, 1, 1, 2, 2, 2, 3, 3, 3}, "STEP");
  EXPECT_EQ(sample_scene(b.model, 0, 0.99, "m").nodes[0].scale, Eigen::Vector3d(1, 1, 1));
  EXPECT_EQ(sample_scene(b.model, 0, 1.0, "m").nodes[0].scale, Eigen::Vector3d(2, 2, 2));
  EXPECT_EQ(sample_scene(b.model, 0, 1.5, "m").nodes[0].scale, Eigen::Vector3d(2, 2, 2));
}

TEST(Animation, CubicSplineReproducesACubicFromItsDerivatives) {
  // p(t) = t³ − 2t on keys 0, 0.5, 2: in/out tangents are p'(t) = 3t² − 2 (per second).
  const auto p = [](double t) { return t * t * t - 2 * t; };
  const auto dp = [](double t) { return 3 * t * t - 2; };
  std::vector<float> values;
  for (double t : {0.0, 0.5, 2.0})
    for (double v : {dp(t), p(t), dp(t)}) values.insert(values.end(), {static_cast<float>(v), 0, 0});
  ModelBuilder b;
  b.channel(1, "translation", {0, 0.5, 2}, values, "CUBICSPLINE");
  for (double t : {0.1, 0.3, 0.7, 1.2, 1.9})
    EXPECT_NEAR(sample_scene(b.model, 0, t, "m").nodes[1].translation.x(), p(t), 1e-6) << t;
}

TEST(Animation, WorldMatricesComposeDownTheTree) {
  ModelBuilder b;
  b.model.nodes[0].rotation = {0, 0, std::sin(M_PI / 4), std::cos(M_PI / 4)};  // 90° about z
  b.model.nodes[1].translation = {1, 0, 0};
  const auto world = world_matrices(b.model, sample_scene(b.model, -1, 0, "m"));
  EXPECT_NEAR((world[1].topRightCorner<3, 1>() - Eigen::Vector3d(1, 3, 3)).norm(), 0, 1e-12);
}

TEST(Animation, NamesAndMalformedSamplers) {
  ModelBuilder b;
  b.model.animations.emplace_back();
  EXPECT_EQ(find_animation(b.model, "Move"), 0);
  EXPECT_EQ(find_animation(b.model, "animation 1"), 1);
  EXPECT_EQ(find_animation(b.model, "Walk"), -1);
  b.channel(1, "translation", {0, 1}, {0, 0, 0, 1, 1}, "LINEAR");  // 5 numbers for 2 VEC3 keys
  b.model.accessors.back().count = 1;
  EXPECT_THROW(sample_scene(b.model, 0, 0.5, "m"), Error);
  ModelBuilder unordered;
  unordered.channel(1, "translation", {1, 0}, {0, 0, 0, 1, 1, 1}, "LINEAR");
  EXPECT_THROW(sample_scene(unordered.model, 0, 0.5, "m"), Error);
}

}  // namespace
}  // namespace sk
