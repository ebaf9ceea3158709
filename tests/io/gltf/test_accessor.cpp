// Validated accessor reading (core/io/gltf/accessor.h) on models built in memory: every component
// type and its normalization, strides, byte offsets, sparse substitution, and each refusal.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "core/base/error.h"
#include "core/io/gltf/accessor.h"

namespace sk {
namespace {

// One buffer holding `bytes`, one view over all of it, one accessor over the view.
struct OneAccessor {
  tinygltf::Model model;

  OneAccessor(const std::vector<unsigned char>& bytes, int component_type, int type, size_t count,
              bool normalized = false, size_t stride = 0, size_t offset = 0) {
    model.buffers.emplace_back();
    model.buffers[0].data = bytes;
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteLength = bytes.size();
    view.byteStride = stride;
    model.bufferViews.push_back(view);
    tinygltf::Accessor a;
    a.bufferView = 0;
    a.byteOffset = offset;
    a.componentType = component_type;
    a.type = type;
    a.count = count;
    a.normalized = normalized;
    model.accessors.push_back(a);
  }
};

template <typename T>
std::vector<unsigned char> bytes_of(const std::vector<T>& values) {
  std::vector<unsigned char> out(values.size() * sizeof(T));
  std::memcpy(out.data(), values.data(), out.size());
  return out;
}

std::string error_of(const tinygltf::Model& model, int accessor = 0) {
  try {
    read_accessor(model, accessor, "f.gltf");
  } catch (const Error& e) {
    EXPECT_EQ(e.where(), "f.gltf");
    return e.problem();
  }
  return "";
}

TEST(GltfAccessor, NormalizedIntegersDecodeAsTheSpecSays) {
  // glTF: signed normalized values are max(c / (2^(n−1) − 1), −1), unsigned ones c / (2^n − 1).
  const auto b = OneAccessor(bytes_of<int8_t>({-128, -127, 0, 127}), TINYGLTF_COMPONENT_TYPE_BYTE,
                             TINYGLTF_TYPE_SCALAR, 4, true);
  EXPECT_EQ(read_accessor(b.model, 0, "f").values, (std::vector<double>{-1, -1, 0, 1}));
  const auto ub = OneAccessor(bytes_of<uint8_t>({0, 51, 255, 0}), TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                              TINYGLTF_TYPE_SCALAR, 3, true);
  EXPECT_EQ(read_accessor(ub.model, 0, "f").values, (std::vector<double>{0, 0.2, 1}));
  const auto s = OneAccessor(bytes_of<int16_t>({-32768, 32767}), TINYGLTF_COMPONENT_TYPE_SHORT,
                             TINYGLTF_TYPE_VEC2, 1, true);
  EXPECT_EQ(read_accessor(s.model, 0, "f").values, (std::vector<double>{-1, 1}));
  const auto us = OneAccessor(bytes_of<uint16_t>({13107, 65535}), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                              TINYGLTF_TYPE_VEC2, 1, true);
  EXPECT_EQ(read_accessor(us.model, 0, "f").values, (std::vector<double>{0.2, 1}));
  const auto raw = OneAccessor(bytes_of<uint16_t>({7, 65535}), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                               TINYGLTF_TYPE_VEC2, 1, false);
  EXPECT_EQ(read_accessor(raw.model, 0, "f").values, (std::vector<double>{7, 65535}));
}

TEST(GltfAccessor, StrideAndOffsetPickInterleavedElements) {
  // Records of 16 bytes: a float xyz followed by 4 bytes of something else; start at record 1.
  std::vector<float> data;
  for (int r = 0; r < 4; ++r) data.insert(data.end(), {float(r), float(10 * r), float(100 * r), -1.0f});
  const auto a = OneAccessor(bytes_of(data), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3, false, 16, 16);
  const AccessorValues v = read_accessor(a.model, 0, "f");
  EXPECT_EQ(v.count, 3);
  EXPECT_EQ(v.components, 3);
  EXPECT_EQ(v.values, (std::vector<double>{1, 10, 100, 2, 20, 200, 3, 30, 300}));
  // One element more than the view holds after the offset.
  auto past = a;
  past.model.accessors[0].count = 4;
  EXPECT_NE(error_of(past.model).find("needs"), std::string::npos) << error_of(past.model);
  auto narrow = a;
  narrow.model.bufferViews[0].byteStride = 8;  // shorter than one VEC3 float element
  EXPECT_NE(error_of(narrow.model).find("byteStride 8"), std::string::npos) << error_of(narrow.model);
}

TEST(GltfAccessor, SparseValuesReplaceTheBaseOrZeros) {
  // Base (1,1,1)×2, sparse: element 1 becomes (5,6,7). Then without a base view: zeros + sparse.
  std::vector<unsigned char> bytes = bytes_of<float>({1, 1, 1, 1, 1, 1, 5, 6, 7});
  const std::vector<unsigned char> index = bytes_of<uint32_t>({1});
  bytes.insert(bytes.end(), index.begin(), index.end());
  OneAccessor a(bytes, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 2);
  tinygltf::BufferView base = a.model.bufferViews[0], values = base, indices = base;
  base.byteLength = 24;
  values.byteOffset = 24;
  values.byteLength = 12;
  indices.byteOffset = 36;
  indices.byteLength = 4;
  a.model.bufferViews = {base, values, indices};
  auto& acc = a.model.accessors[0];
  acc.sparse.isSparse = true;
  acc.sparse.count = 1;
  acc.sparse.values.bufferView = 1;
  acc.sparse.values.byteOffset = 0;
  acc.sparse.indices.bufferView = 2;
  acc.sparse.indices.byteOffset = 0;
  acc.sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  EXPECT_EQ(read_accessor(a.model, 0, "f").values, (std::vector<double>{1, 1, 1, 5, 6, 7}));
  acc.bufferView = -1;
  EXPECT_EQ(read_accessor(a.model, 0, "f").values, (std::vector<double>{0, 0, 0, 5, 6, 7}));
  auto out_of_range = a;
  std::memset(out_of_range.model.buffers[0].data.data() + 36, 2, 1);  // sparse index 2 of 2 elements
  EXPECT_NE(error_of(out_of_range.model).find("sparse index"), std::string::npos) << error_of(out_of_range.model);
  auto none = a;
  none.model.accessors[0].sparse.isSparse = false;
  EXPECT_NE(error_of(none.model).find("neither a bufferView nor sparse"), std::string::npos);
}

TEST(GltfAccessor, RefusesWhatCannotBeRead) {
  const auto good = OneAccessor(bytes_of<float>({0, 1, 2}), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 1);
  EXPECT_EQ(error_of(good.model), "");
  EXPECT_NE(error_of(good.model, 3).find("missing accessor 3"), std::string::npos);
  auto m = good;
  m.model.accessors[0].componentType = 5131;
  EXPECT_NE(error_of(m.model).find("invalid component type"), std::string::npos);
  m = good;
  m.model.accessors[0].type = TINYGLTF_TYPE_MAT4;
  EXPECT_NE(error_of(m.model).find("unsupported type"), std::string::npos);
  m = good;
  m.model.accessors[0].count = 0;
  EXPECT_NE(error_of(m.model).find("invalid element count 0"), std::string::npos);
  m = good;
  m.model.accessors[0].bufferView = 4;
  EXPECT_NE(error_of(m.model).find("missing bufferView 4"), std::string::npos);
  m = good;
  m.model.bufferViews[0].buffer = 2;
  EXPECT_NE(error_of(m.model).find("missing buffer 2"), std::string::npos);
  m = good;
  m.model.bufferViews[0].byteLength = 400;
  EXPECT_NE(error_of(m.model).find("runs past the end"), std::string::npos);
  const auto inf = OneAccessor(bytes_of<float>({0, std::numeric_limits<float>::infinity(), 2}),
                               TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 1);
  EXPECT_NE(error_of(inf.model).find("non-finite"), std::string::npos);
}

TEST(GltfAccessor, IndicesMustBeUnsignedScalarsInRange) {
  const auto ok = OneAccessor(bytes_of<uint16_t>({0, 2, 1}), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                              TINYGLTF_TYPE_SCALAR, 3);
  EXPECT_EQ(read_indices(ok.model, 0, 3, "f"), (std::vector<uint32_t>{0, 2, 1}));
  try {
    read_indices(ok.model, 0, 2, "f.gltf");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(e.problem().find("uses vertex 2 but the primitive has 2 vertices"), std::string::npos) << e.problem();
  }
  const auto f = OneAccessor(bytes_of<float>({0, 1, 2}), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 3);
  EXPECT_THROW(read_indices(f.model, 0, 3, "f"), Error);
  const auto normalized = OneAccessor(bytes_of<uint8_t>({0, 1, 2}), TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                      TINYGLTF_TYPE_SCALAR, 3, true);
  EXPECT_THROW(read_indices(normalized.model, 0, 3, "f"), Error);
}

}  // namespace
}  // namespace sk
