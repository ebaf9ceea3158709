#include "core/io/gltf/compact.h"

#include <string>
#include <vector>

namespace sk {
namespace {

// Extensions known to refer to no accessor or buffer view.
bool harmless_extension(const std::string& name) {
  return name.rfind("KHR_materials_", 0) == 0 || name == "KHR_texture_transform" ||
         name == "KHR_lights_punctual" || name == "KHR_mesh_quantization" ||
         name == "FB_ngon_encoding" || name == "KHR_xmp_json_ld";
}

template <typename F>
void for_each_accessor_ref(tinygltf::Model& model, F&& visit) {
  for (auto& mesh : model.meshes)
    for (auto& prim : mesh.primitives) {
      for (auto& [name, index] : prim.attributes) visit(index);
      if (prim.indices >= 0) visit(prim.indices);
      for (auto& target : prim.targets)
        for (auto& [name, index] : target) visit(index);
    }
  for (auto& skin : model.skins)
    if (skin.inverseBindMatrices >= 0) visit(skin.inverseBindMatrices);
  for (auto& animation : model.animations)
    for (auto& sampler : animation.samplers) {
      visit(sampler.input);
      visit(sampler.output);
    }
}

template <typename F>
void for_each_view_ref(tinygltf::Model& model, F&& visit) {
  for (auto& accessor : model.accessors) {
    if (accessor.bufferView >= 0) visit(accessor.bufferView);
    if (accessor.sparse.isSparse) {
      visit(accessor.sparse.indices.bufferView);
      visit(accessor.sparse.values.bufferView);
    }
  }
  for (auto& image : model.images)
    if (image.bufferView >= 0) visit(image.bufferView);
}

// Keeps the elements with keep[i], returns old index → new index (−1 when dropped).
template <typename T>
std::vector<int> keep_only(std::vector<T>& items, const std::vector<char>& keep) {
  std::vector<int> renumber(items.size(), -1);
  std::vector<T> kept;
  for (size_t i = 0; i < items.size(); ++i)
    if (keep[i]) {
      renumber[i] = static_cast<int>(kept.size());
      kept.push_back(std::move(items[i]));
    }
  items = std::move(kept);
  return renumber;
}

bool valid(int index, size_t size) { return index >= 0 && static_cast<size_t>(index) < size; }

}  // namespace

bool drop_unused_data(tinygltf::Model& model) {
  for (const auto& name : model.extensionsUsed)
    if (!harmless_extension(name)) return false;
  bool dangling = false;
  for_each_accessor_ref(model, [&](int& i) { dangling |= !valid(i, model.accessors.size()); });
  for_each_view_ref(model, [&](int& i) { dangling |= !valid(i, model.bufferViews.size()); });
  for (const auto& view : model.bufferViews)
    dangling |= !valid(view.buffer, model.buffers.size()) ||
                view.byteOffset > model.buffers[view.buffer].data.size() ||
                view.byteLength > model.buffers[view.buffer].data.size() - view.byteOffset;
  if (dangling) return false;

  std::vector<char> used(model.accessors.size(), 0);
  for_each_accessor_ref(model, [&](int& i) { used[i] = 1; });
  const auto accessor_map = keep_only(model.accessors, used);
  for_each_accessor_ref(model, [&](int& i) { i = accessor_map[i]; });

  std::vector<char> view_used(model.bufferViews.size(), 0);
  for_each_view_ref(model, [&](int& i) { view_used[i] = 1; });
  const auto view_map = keep_only(model.bufferViews, view_used);
  for_each_view_ref(model, [&](int& i) { i = view_map[i]; });

  // Pack each buffer: its live views in order, each at a 4-byte boundary.
  std::vector<std::vector<unsigned char>> packed(model.buffers.size());
  for (auto& view : model.bufferViews) {
    auto& out = packed[view.buffer];
    const auto& in = model.buffers[view.buffer].data;
    out.resize((out.size() + 3) / 4 * 4, 0);
    const size_t offset = out.size();
    out.insert(out.end(), in.begin() + static_cast<std::ptrdiff_t>(view.byteOffset),
               in.begin() + static_cast<std::ptrdiff_t>(view.byteOffset + view.byteLength));
    view.byteOffset = offset;
  }
  std::vector<char> buffer_used(model.buffers.size(), 0);
  for (size_t b = 0; b < model.buffers.size(); ++b) {
    model.buffers[b].data = std::move(packed[b]);
    buffer_used[b] = !model.buffers[b].data.empty();
  }
  const auto buffer_map = keep_only(model.buffers, buffer_used);
  for (auto& view : model.bufferViews) view.buffer = buffer_map[view.buffer];
  return true;
}

}  // namespace sk
