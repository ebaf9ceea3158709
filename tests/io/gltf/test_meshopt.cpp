// decode_meshopt (core/io/gltf/meshopt.h) on buffer views compressed here with meshoptimizer's own
// encoder, one view per mode and filter: lossless modes come back exactly, filtered ones within
// the filter's precision; the extension leaves the model; a stream cut short is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include <meshoptimizer.h>

#include "core/base/error.h"
#include "core/io/gltf/meshopt.h"

namespace sk {
namespace {

// A model with a compressed buffer 0 and a fallback buffer 1 without data, whose views are added
// one by one with their bytes before compression.
struct Compressing {
  tinygltf::Model model;
  size_t fallback_size = 0;

  Compressing() {
    model.buffers.resize(2);
    tinygltf::Value::Object fallback{{"fallback", tinygltf::Value(true)}};
    model.buffers[1].extensions[kMeshoptExtension] = tinygltf::Value(fallback);
    model.extensionsUsed = model.extensionsRequired = {kMeshoptExtension, "KHR_mesh_quantization"};
  }

  // Adds a view of `count` elements of `stride` bytes (`raw`, as the encoder expects them) in
  // `mode` and `filter`; returns its index.
  int add(const std::vector<unsigned char>& encoded, size_t count, size_t stride, const char* mode, const char* filter) {
    auto& data = model.buffers[0].data;
    tinygltf::Value::Object ext{{"buffer", tinygltf::Value(0)},
                                {"byteOffset", tinygltf::Value(static_cast<int>(data.size()))},
                                {"byteLength", tinygltf::Value(static_cast<int>(encoded.size()))},
                                {"byteStride", tinygltf::Value(static_cast<int>(stride))},
                                {"count", tinygltf::Value(static_cast<int>(count))},
                                {"mode", tinygltf::Value(std::string(mode))},
                                {"filter", tinygltf::Value(std::string(filter))}};
    data.insert(data.end(), encoded.begin(), encoded.end());
    tinygltf::BufferView view;
    view.buffer = 1;
    view.byteOffset = fallback_size;
    view.byteLength = count * stride;
    view.extensions[kMeshoptExtension] = tinygltf::Value(ext);
    fallback_size += (count * stride + 3) / 4 * 4;
    model.bufferViews.push_back(view);
    return static_cast<int>(model.bufferViews.size()) - 1;
  }

  int add_vertices(const void* bytes, size_t count, size_t stride, const char* filter) {
    std::vector<unsigned char> out(meshopt_encodeVertexBufferBound(count, stride));
    out.resize(meshopt_encodeVertexBuffer(out.data(), out.size(), bytes, count, stride));
    return add(out, count, stride, "ATTRIBUTES", filter);
  }

  int add_indices(const std::vector<uint32_t>& indices, bool triangles) {
    std::vector<unsigned char> out(triangles ? meshopt_encodeIndexBufferBound(indices.size(), 64)
                                             : meshopt_encodeIndexSequenceBound(indices.size(), 64));
    out.resize(triangles ? meshopt_encodeIndexBuffer(out.data(), out.size(), indices.data(), indices.size())
                         : meshopt_encodeIndexSequence(out.data(), out.size(), indices.data(), indices.size()));
    return add(out, indices.size(), 4, triangles ? "TRIANGLES" : "INDICES", "NONE");
  }

  // decode_meshopt on the model, its fallback buffer loaded as zeros (as from a uri).
  void decode() {
    model.buffers[1].data.assign(fallback_size, 0);
    decode_meshopt(model, "in.glb");
  }

  template <typename T>
  std::vector<T> decoded(int view, size_t count) const {
    std::vector<T> values(count);
    const tinygltf::BufferView& v = model.bufferViews[view];
    std::memcpy(values.data(), model.buffers[v.buffer].data.data() + v.byteOffset, count * sizeof(T));
    return values;
  }
};

TEST(Meshopt, EveryModeAndFilterDecodes) {
  Compressing c;
  const std::vector<float> positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0.5f, 0.25f, -2, 3};
  const int plain = c.add_vertices(positions.data(), 5, 12, "NONE");
  const std::vector<uint32_t> triangles = {0, 1, 2, 2, 3, 0, 1, 4, 2};
  const int tris = c.add_indices(triangles, true);
  const std::vector<uint32_t> sequence = {0, 1, 1, 2, 3, 4, 4, 0};
  const int seq = c.add_indices(sequence, false);

  const std::vector<float> normals = {0, 0, 1, 0, 0.6f, 0.8f, 0, 0, -1, 0, 0, 0};  // xyz + w per element
  std::vector<int16_t> oct(12);
  meshopt_encodeFilterOct(oct.data(), 3, 8, 16, normals.data());
  const int octahedral = c.add_vertices(oct.data(), 3, 8, "OCTAHEDRAL");
  const float half = std::sqrt(0.5f);
  const std::vector<float> quats = {0, 0, 0, 1, half, 0, 0, half, 0, -half, 0, half};
  std::vector<int16_t> quat(12);
  meshopt_encodeFilterQuat(quat.data(), 3, 8, 12, quats.data());
  const int quaternion = c.add_vertices(quat.data(), 3, 8, "QUATERNION");
  const std::vector<float> times = {0.0f, 0.125f, 1.5f, 1000.25f};
  std::vector<uint32_t> exp(4);
  meshopt_encodeFilterExp(exp.data(), 4, 4, 20, times.data());
  const int exponential = c.add_vertices(exp.data(), 4, 4, "EXPONENTIAL");

  c.decode();
  EXPECT_EQ(c.decoded<float>(plain, positions.size()), positions);
  const auto got_tris = c.decoded<uint32_t>(tris, triangles.size());
  for (size_t t = 0; t < triangles.size(); t += 3) {  // the codec may rotate a triangle's corners
    bool same = false;
    for (int r = 0; r < 3; ++r)
      same |= got_tris[t] == triangles[t + r] && got_tris[t + 1] == triangles[t + (r + 1) % 3] &&
              got_tris[t + 2] == triangles[t + (r + 2) % 3];
    EXPECT_TRUE(same) << "triangle " << t / 3;
  }
  EXPECT_EQ(c.decoded<uint32_t>(seq, sequence.size()), sequence);
  const auto got_oct = c.decoded<int16_t>(octahedral, 12);
  for (size_t k = 0; k < 12; ++k)
    if (k % 4 != 3) {  // w is not encoded
      EXPECT_NEAR(got_oct[k] / 32767.0, normals[k], 1e-3) << k;
    }
  const auto got_quat = c.decoded<int16_t>(quaternion, 12);
  for (size_t q = 0; q < 3; ++q) {  // q and -q are the same rotation
    double same = 0, flipped = 0;
    for (size_t k = 4 * q; k < 4 * q + 4; ++k) {
      same = std::max(same, std::abs(got_quat[k] / 32767.0 - quats[k]));
      flipped = std::max(flipped, std::abs(got_quat[k] / 32767.0 + quats[k]));
    }
    EXPECT_LT(std::min(same, flipped), 2e-3) << "quaternion " << q;
  }
  const auto got_exp = c.decoded<float>(exponential, 4);
  for (size_t k = 0; k < 4; ++k) EXPECT_NEAR(got_exp[k], times[k], std::abs(times[k]) * 1e-5) << k;

  for (const auto& view : c.model.bufferViews) EXPECT_TRUE(view.extensions.empty());
  EXPECT_TRUE(c.model.buffers[1].extensions.empty());
  EXPECT_EQ(c.model.extensionsUsed, std::vector<std::string>{"KHR_mesh_quantization"});
  EXPECT_EQ(c.model.extensionsRequired, std::vector<std::string>{"KHR_mesh_quantization"});
}

TEST(Meshopt, StreamCutShortIsRefusedNamingTheView) {
  Compressing c;
  const std::vector<float> positions(300, 0.5f);
  c.add_vertices(positions.data(), 100, 12, "NONE");
  c.model.buffers[0].data.resize(c.model.buffers[0].data.size() / 2);
  try {
    c.decode();
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where(), "in.glb");
    EXPECT_NE(std::string(e.what()).find("buffer view 0: EXT_meshopt_compression data lies outside its buffer"),
              std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sk
