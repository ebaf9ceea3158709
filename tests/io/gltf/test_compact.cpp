// Dropping what a glTF write replaced (core/io/gltf/compact.h): views and bytes the write stopped
// using leave the buffers, the rest keeps its index, bytes and alignment.
#include <gtest/gtest.h>

#include <numeric>

#include "core/io/gltf/compact.h"

namespace sk {
namespace {

// One buffer of 32 bytes 0..31; view v covers bytes [8v, 8v+8); accessor a uses view a.
tinygltf::Model four_views() {
  tinygltf::Model model;
  model.buffers.emplace_back();
  model.buffers[0].data.resize(32);
  std::iota(model.buffers[0].data.begin(), model.buffers[0].data.end(), 0);
  for (int v = 0; v < 4; ++v) {
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = 8 * v;
    view.byteLength = 8;
    model.bufferViews.push_back(view);
    tinygltf::Accessor accessor;
    accessor.bufferView = v;
    accessor.count = 2;
    accessor.type = TINYGLTF_TYPE_SCALAR;
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    model.accessors.push_back(accessor);
  }
  tinygltf::Primitive prim;
  for (int a = 0; a < 4; ++a) prim.attributes[std::string{'A', static_cast<char>('0' + a)}] = a;
  model.meshes.emplace_back();
  model.meshes[0].primitives.push_back(prim);
  return model;
}

TEST(GltfCompact, ReplacedDataLeavesAndTheRestKeepsItsBytes) {
  const tinygltf::Model before = four_views();
  tinygltf::Model model = before;
  model.meshes[0].primitives[0].attributes.erase("A1");  // the write replaced accessor 1
  EXPECT_EQ(accessor_uses(model), (std::vector<int>{1, 0, 1, 1}));
  drop_replaced_data(before, model, {});
  ASSERT_EQ(model.accessors.size(), 3u);
  ASSERT_EQ(model.bufferViews.size(), 3u);
  EXPECT_EQ(model.meshes[0].primitives[0].attributes.at("A3"), 2);
  EXPECT_EQ(model.buffers[0].data.size(), 24u);
  for (const auto& [name, a] : model.meshes[0].primitives[0].attributes) {
    const auto& view = model.bufferViews[model.accessors[a].bufferView];
    EXPECT_EQ(model.buffers[0].data[view.byteOffset], 8 * (name[1] - '0')) << name;  // its own bytes
  }
}

TEST(GltfCompact, UnknownExtensionKeepsIndicesButBytesArePacked) {
  tinygltf::Model before = four_views();
  before.extensionsUsed.push_back("VENDOR_refs");  // may hold accessor or view indices
  before.bufferViews[3].byteOffset = 24;
  tinygltf::Model model = before;
  model.meshes[0].primitives[0].attributes.erase("A1");
  model.bufferViews[1].byteLength = 4;  // a view an extension still uses, now shorter
  drop_replaced_data(before, model, {});
  EXPECT_EQ(model.accessors.size(), 4u);
  EXPECT_EQ(model.bufferViews.size(), 4u);
  EXPECT_EQ(model.buffers[0].data.size(), 28u);
  EXPECT_EQ(model.bufferViews[2].byteOffset, 12u);
  EXPECT_EQ(model.buffers[0].data[model.bufferViews[2].byteOffset], 16);
}

TEST(GltfCompact, AViewThatMovesUpForItsAlignmentKeepsItsBytes) {
  tinygltf::Model before = four_views();
  before.bufferViews[0].byteLength = 6;   // bytes 6 and 7 are no view's
  before.bufferViews[1].byteOffset = 7;  // offset 3 modulo 4: goes to 11, past where it was
  before.bufferViews[1].byteLength = 2;
  before.bufferViews.resize(2);
  before.accessors.resize(2);
  before.meshes[0].primitives[0].attributes = {{"A0", 0}, {"A1", 1}};
  tinygltf::Model model = before;
  drop_replaced_data(before, model, {});
  EXPECT_EQ(model.bufferViews[1].byteOffset, 11u);
  EXPECT_EQ(model.buffers[0].data,
            (std::vector<unsigned char>{0, 1, 2, 3, 4, 5, 0, 0, 0, 0, 0, 7, 8}));
}

TEST(GltfCompact, ReleasedViewsLeave) {
  tinygltf::Model before = four_views();
  before.meshes[0].primitives[0].attributes.erase("A2");  // view 2: a decoded compressed stream
  before.accessors.erase(before.accessors.begin() + 2);
  before.accessors[2].bufferView = 3;
  before.meshes[0].primitives[0].attributes["A3"] = 2;
  tinygltf::Model model = before;
  drop_replaced_data(before, model, {2});
  ASSERT_EQ(model.bufferViews.size(), 3u);
  EXPECT_EQ(model.accessors[2].bufferView, 2);
  EXPECT_EQ(model.buffers[0].data.size(), 24u);
  EXPECT_EQ(model.buffers[0].data[model.bufferViews[2].byteOffset], 24);
}

}  // namespace
}  // namespace sk
