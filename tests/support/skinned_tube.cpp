#include "tests/support/skinned_tube.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

namespace sk::test {
namespace {

using json = nlohmann::json;

constexpr int kFloat = 5126, kUshort = 5123, kUint = 5125;

struct Buffer {
  std::string bytes;
  json views = json::array(), accessors = json::array();

  template <class T>
  int add(const std::vector<T>& values, int component, const std::string& type, int count) {
    while (bytes.size() % 4) bytes.push_back('\0');
    views.push_back({{"buffer", 0}, {"byteOffset", bytes.size()}, {"byteLength", values.size() * sizeof(T)}});
    bytes.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
    accessors.push_back({{"bufferView", views.size() - 1}, {"componentType", component}, {"type", type}, {"count", count}});
    return static_cast<int>(accessors.size()) - 1;
  }

  // A float VEC3 accessor with the component-wise min and max glTF requires of POSITION data.
  int add_bounded_vec3(const std::vector<float>& values) {
    const int count = static_cast<int>(values.size() / 3);
    const int a = add(values, kFloat, "VEC3", count);
    json lo = json::array(), hi = json::array();
    for (int c = 0; c < 3; ++c) {
      float l = values[c], h = values[c];
      for (int i = 1; i < count; ++i) l = std::min(l, values[3 * i + c]), h = std::max(h, values[3 * i + c]);
      lo.push_back(l), hi.push_back(h);
    }
    accessors[a]["min"] = lo;
    accessors[a]["max"] = hi;
    return a;
  }
};

}  // namespace

Eigen::Vector3d tube_vertex(const SkinnedTube& tube, int v) {
  const int r = v / tube.segments, s = v % tube.segments;
  const double a = 2 * M_PI * s / tube.segments;
  return {tube.length * r / (tube.rings - 1), tube.radius * std::cos(a), tube.radius * std::sin(a)};
}

double tube_elbow_weight(const SkinnedTube& tube, const Eigen::Vector3d& x) {
  const double t = std::clamp((x.x() - (tube.elbow - tube.blend)) / (2 * tube.blend), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

Eigen::Vector3d tube_swell(const SkinnedTube& tube, const Eigen::Vector3d& x) {
  return 0.1 * std::exp(-std::pow((x.x() - 0.5 * tube.elbow) / 0.3, 2)) * Eigen::Vector3d(0, x.y(), x.z());
}

std::string write_skinned_tube(const std::string& dir, const std::string& name, const SkinnedTube& tube) {
  const int n = tube.rings * tube.segments;
  std::vector<float> position, swell, weights0, weights1;
  std::vector<uint16_t> joints0, joints1;
  for (int v = 0; v < n; ++v) {
    const Eigen::Vector3d x = tube_vertex(tube, v), d = tube_swell(tube, x);
    const double w = tube_elbow_weight(tube, x);
    for (int c = 0; c < 3; ++c) {
      position.push_back(static_cast<float>(x[c]));
      swell.push_back(static_cast<float>(d[c]));
    }
    // A joint at zero weight is written as 0, as glTF asks of unused slots.
    const uint16_t elbow = w > 0 ? 1 : 0, set1 = w > 0 ? (tube.repeated_joint ? 1 : 2) : 0;
    joints0.insert(joints0.end(), {0, elbow, 0, 0});
    weights0.insert(weights0.end(), {static_cast<float>(1 - w), static_cast<float>(0.75 * w), 0, 0});
    joints1.insert(joints1.end(), {set1, 0, 0, 0});
    weights1.insert(weights1.end(), {static_cast<float>(w - static_cast<float>(0.75 * w)), 0, 0, 0});
  }
  std::vector<uint32_t> indices;
  for (int r = 0; r + 1 < tube.rings; ++r)
    for (int s = 0; s < tube.segments; ++s) {
      const uint32_t a = r * tube.segments + s, b = r * tube.segments + (s + 1) % tube.segments,
                     c = b + tube.segments, d = a + tube.segments;
      indices.insert(indices.end(), {a, b, c, a, c, d});
    }
  Buffer buffer;
  json attributes = {{"POSITION", buffer.add_bounded_vec3(position)}};
  const int index_accessor = buffer.add(indices, kUint, "SCALAR", static_cast<int>(indices.size()));
  const int swell_accessor = buffer.add_bounded_vec3(swell);
  json gltf = {{"asset", {{"version", "2.0"}}}, {"scene", 0}};
  json mesh_node = {{"name", "tube"}, {"mesh", 0}};
  json nodes = json::array();
  if (tube.skinned) {
    attributes["JOINTS_0"] = buffer.add(joints0, kUshort, "VEC4", n);
    attributes["WEIGHTS_0"] = buffer.add(weights0, kFloat, "VEC4", n);
    attributes["JOINTS_1"] = buffer.add(joints1, kUshort, "VEC4", n);
    attributes["WEIGHTS_1"] = buffer.add(weights1, kFloat, "VEC4", n);
    // Joints root, elbow and (unless the elbow repeats) forearm, which sits on the elbow: the
    // elbow and the forearm bind and move alike.
    const int joints = tube.repeated_joint ? 2 : 3;
    std::vector<float> inverse_bind(16 * joints, 0.0f);
    for (int j = 0; j < joints; ++j) {
      for (int k = 0; k < 4; ++k) inverse_bind[16 * j + 5 * k] = 1;
      if (j > 0) inverse_bind[16 * j + 12] = static_cast<float>(-tube.elbow);  // column-major translation
    }
    const int ibm = buffer.add(inverse_bind, kFloat, "MAT4", joints);
    const std::vector<float> times = {0, 1};
    const float half = static_cast<float>(tube.bend_degrees * M_PI / 360);
    std::vector<float> rotations = {0, 0, 0, 1, 0, 0, std::sin(half), std::cos(half)};
    if (tube.interpolation == "CUBICSPLINE")  // zero tangents around each key
      rotations = {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, std::sin(half), std::cos(half), 0, 0, 0, 0};
    const int input = buffer.add(times, kFloat, "SCALAR", 2);
    buffer.accessors.back()["min"] = {0};
    buffer.accessors.back()["max"] = {1};
    const int output = buffer.add(rotations, kFloat, "VEC4", static_cast<int>(rotations.size() / 4));
    nodes.push_back({{"name", "root"}, {"children", json::array({1})}});
    nodes.push_back({{"name", "elbow"}, {"translation", {tube.elbow, 0, 0}}});
    if (!tube.repeated_joint) nodes.back()["children"] = json::array({3});
    mesh_node["skin"] = 0;
    const json joint_nodes = tube.repeated_joint ? json{0, 1} : json{0, 1, 3};
    gltf["skins"] = json::array({json{{"joints", joint_nodes}, {"inverseBindMatrices", ibm}}});
    const json sampler = {{"input", input}, {"output", output}, {"interpolation", tube.interpolation}};
    const json channel = {{"sampler", 0}, {"target", {{"node", 1}, {"path", "rotation"}}}};
    gltf["animations"] = json::array(
        {json{{"name", "Bend"}, {"samplers", json::array({sampler})}, {"channels", json::array({channel})}}});
  }
  nodes.push_back(mesh_node);
  if (tube.skinned && !tube.repeated_joint) nodes.push_back({{"name", "forearm"}});
  gltf["nodes"] = nodes;
  gltf["scenes"] = json::array({json{{"nodes", tube.skinned ? json{0, 2} : json::array({0})}}});
  json primitive = {{"attributes", attributes}, {"indices", index_accessor}, {"mode", 4}};
  primitive["targets"] = json::array({json{{"POSITION", swell_accessor}}});
  json mesh = {{"name", "tube"}, {"weights", {tube.swell_weight}}, {"primitives", json::array({primitive})}};
  mesh["extras"] = json{{"targetNames", {"Swell"}}};
  gltf["meshes"] = json::array({mesh});
  gltf["accessors"] = buffer.accessors;
  gltf["bufferViews"] = buffer.views;
  gltf["buffers"] = json::array({json{{"byteLength", buffer.bytes.size()}, {"uri", name + ".bin"}}});
  std::ofstream(dir + "/" + name + ".bin", std::ios::binary) << buffer.bytes;
  const std::string path = dir + "/" + name + ".gltf";
  std::ofstream(path) << gltf.dump();
  return path;
}

}  // namespace sk::test
