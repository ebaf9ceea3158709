#include "core/io/gltf/compact.h"

#include <algorithm>
#include <cstring>
#include <string>

namespace sk {
namespace {

// Extensions known to refer to no accessor or buffer view.
bool harmless_extension(const std::string& name) {
  return name.rfind("KHR_materials_", 0) == 0 || name == "KHR_texture_transform" ||
         name == "KHR_lights_punctual" || name == "KHR_mesh_quantization" ||
         name == "FB_ngon_encoding" || name == "KHR_xmp_json_ld";
}

template <typename Model, typename F>
void for_each_accessor_ref(Model& model, F&& visit) {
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

template <typename Model, typename F>
void for_each_view_ref(Model& model, F&& visit) {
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

bool valid(int index, size_t size) { return index >= 0 && static_cast<size_t>(index) < size; }

template <typename Model, typename F>
std::vector<int> count_uses(Model& model, size_t size, F&& for_each) {
  std::vector<int> uses(size, 0);
  for_each(model, [&](const int& i) {
    if (valid(i, size)) ++uses[i];
  });
  return uses;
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

// Elements the input used and the write no longer does.
std::vector<char> still_needed(const std::vector<int>& before, const std::vector<int>& after) {
  std::vector<char> keep(after.size(), 1);
  for (size_t i = 0; i < after.size(); ++i) keep[i] = !(i < before.size() && before[i] > 0 && after[i] == 0);
  return keep;
}

bool dangling_references(const tinygltf::Model& model) {
  bool dangling = false;
  for_each_accessor_ref(model, [&](const int& i) { dangling |= !valid(i, model.accessors.size()); });
  for_each_view_ref(model, [&](const int& i) { dangling |= !valid(i, model.bufferViews.size()); });
  for (const auto& view : model.bufferViews)
    dangling |= !valid(view.buffer, model.buffers.size()) ||
                view.byteOffset > model.buffers[view.buffer].data.size() ||
                view.byteLength > model.buffers[view.buffer].data.size() - view.byteOffset;
  return dangling;
}

void drop_replaced_objects(const tinygltf::Model& before, tinygltf::Model& model, const std::vector<int>& released) {
  for (const auto& name : model.extensionsUsed)
    if (!harmless_extension(name)) return;
  const auto accessor_map = keep_only(
      model.accessors, still_needed(accessor_uses(before), accessor_uses(model)));
  for_each_accessor_ref(model, [&](int& i) { i = accessor_map[i]; });
  std::vector<char> keep_views = still_needed(view_uses(before), view_uses(model));
  const std::vector<int> uses = view_uses(model);
  for (int v : released)
    if (valid(v, keep_views.size()) && uses[v] == 0) keep_views[v] = 0;
  const auto view_map = keep_only(model.bufferViews, keep_views);
  for_each_view_ref(model, [&](int& i) { i = view_map[i]; });
}

// A stretch of overlapping views of one buffer: its bytes [from, to) go to `at`.
struct Run {
  size_t from = 0, to = 0, at = 0;
};

// Moves each run's bytes to its place, zeros between runs; `size`: the packed size. Done in
// place when no run moves up (runs are in order, so each reads bytes no earlier one wrote), else
// into a new buffer of the packed size.
void move_runs(std::vector<unsigned char>& data, const std::vector<Run>& runs, size_t size) {
  const bool in_place = std::all_of(runs.begin(), runs.end(), [](const Run& r) { return r.at <= r.from; });
  std::vector<unsigned char> packed;
  if (!in_place) packed.resize(size, 0);
  unsigned char* out = in_place ? data.data() : packed.data();
  size_t end = 0;
  for (const Run& run : runs) {
    std::fill(out + end, out + run.at, 0);
    std::memmove(out + run.at, data.data() + run.from, run.to - run.from);
    end = run.at + (run.to - run.from);
  }
  if (in_place) data.resize(size);
  else data = std::move(packed);
}

// Each buffer's bytes that views cover, in order; a view keeps its offset modulo 4.
void pack_buffers(tinygltf::Model& model) {
  std::vector<std::vector<size_t>> views_of(model.buffers.size());
  for (size_t v = 0; v < model.bufferViews.size(); ++v) views_of[model.bufferViews[v].buffer].push_back(v);
  std::vector<char> buffer_used(model.buffers.size(), 0);
  for (size_t b = 0; b < model.buffers.size(); ++b) {
    auto& views = views_of[b];
    std::sort(views.begin(), views.end(), [&](size_t x, size_t y) {
      return model.bufferViews[x].byteOffset < model.bufferViews[y].byteOffset;
    });
    std::vector<Run> runs;
    size_t size = 0;  // of the packed buffer so far
    for (size_t v : views) {
      auto& view = model.bufferViews[v];
      if (size == 0 || view.byteOffset >= runs.back().to) {
        runs.push_back({view.byteOffset, view.byteOffset, (size + 3) / 4 * 4 + view.byteOffset % 4});
        size = runs.back().at;
      }
      Run& run = runs.back();
      const size_t end = view.byteOffset + view.byteLength;
      if (end > run.to) {
        size += end - run.to;
        run.to = end;
      }
      view.byteOffset = run.at + (view.byteOffset - run.from);
    }
    move_runs(model.buffers[b].data, runs, size);
    buffer_used[b] = !views.empty();
  }
  const auto buffer_map = keep_only(model.buffers, buffer_used);
  for (auto& view : model.bufferViews) view.buffer = buffer_map[view.buffer];
}

}  // namespace

std::vector<int> accessor_uses(const tinygltf::Model& model) {
  return count_uses(model, model.accessors.size(), [](auto& m, auto&& f) { for_each_accessor_ref(m, f); });
}

std::vector<int> view_uses(const tinygltf::Model& model) {
  return count_uses(model, model.bufferViews.size(), [](auto& m, auto&& f) { for_each_view_ref(m, f); });
}

void drop_replaced_data(const tinygltf::Model& before, tinygltf::Model& model, const std::vector<int>& released) {
  if (dangling_references(model)) return;
  drop_replaced_objects(before, model, released);
  for (const auto& view : model.bufferViews)
    if (!view.extensions.empty()) return;
  pack_buffers(model);
}

}  // namespace sk
