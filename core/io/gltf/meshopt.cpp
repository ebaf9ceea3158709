#include "core/io/gltf/meshopt.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include <meshoptimizer.h>
#include <nlohmann/json.hpp>

#include "core/base/error.h"
#include "core/io/gltf/accessor.h"

namespace sk {
namespace {

// The extension's description of one compressed view.
struct Compressed {
  int buffer = -1;
  size_t offset = 0, length = 0, stride = 0, count = 0;
  std::string mode, filter = "NONE";
};

// The member as a size: 0 when absent, SIZE_MAX (refused by every bounds check) when negative or huge.
size_t size_member(const tinygltf::Value& v, const char* key) {
  if (!v.Has(key) || !v.Get(key).IsNumber()) return 0;
  const double d = v.Get(key).GetNumberAsDouble();
  return d >= 0 && d < 0x1p53 ? static_cast<size_t>(d) : SIZE_MAX;
}

Compressed described(const tinygltf::Value& v, const std::string& path, const std::string& what) {
  Compressed c;
  if (!v.Has("buffer") || !v.Get("buffer").IsInt() || !v.Has("mode") || !v.Get("mode").IsString())
    throw Error(path, what + "lacks buffer or mode");
  c.buffer = v.Get("buffer").Get<int>();
  c.offset = size_member(v, "byteOffset");
  c.length = size_member(v, "byteLength");
  c.stride = size_member(v, "byteStride");
  c.count = size_member(v, "count");
  c.mode = v.Get("mode").Get<std::string>();
  if (v.Has("filter") && v.Get("filter").IsString()) c.filter = v.Get("filter").Get<std::string>();
  return c;
}

// Applies the view's filter in place on decoded ATTRIBUTES data.
void unfilter(std::vector<unsigned char>& bytes, const Compressed& c, const std::string& path,
              const std::string& what) {
  if (c.filter == "NONE") return;
  if (c.filter == "OCTAHEDRAL" && (c.stride == 4 || c.stride == 8))
    return meshopt_decodeFilterOct(bytes.data(), c.count, c.stride);
  if (c.filter == "QUATERNION" && c.stride == 8) return meshopt_decodeFilterQuat(bytes.data(), c.count, c.stride);
  if (c.filter == "EXPONENTIAL" && c.stride % 4 == 0)
    return meshopt_decodeFilterExp(bytes.data(), c.count, c.stride);
  throw Error(path, what + "has filter " + c.filter + " with byteStride " + std::to_string(c.stride));
}

std::vector<unsigned char> decoded(const tinygltf::Model& model, const Compressed& c, const std::string& path,
                                   const std::string& what) {
  if (c.buffer < 0 || c.buffer >= static_cast<int>(model.buffers.size()) ||
      c.offset > model.buffers[c.buffer].data.size() || c.length > model.buffers[c.buffer].data.size() - c.offset)
    throw Error(path, what + "lies outside its buffer");
  if (c.stride == 0 || c.stride > 256 || c.count == 0 || c.count > static_cast<size_t>(kMaxAccessorCount))
    throw Error(path, what + "has no byteStride or count, or too large a count");
  std::vector<unsigned char> bytes(c.count * c.stride);
  const unsigned char* in = model.buffers[c.buffer].data.data() + c.offset;
  const bool index_size = c.stride == 2 || c.stride == 4;
  int status = -1;
  if (c.mode == "ATTRIBUTES" && c.stride % 4 == 0)
    status = meshopt_decodeVertexBuffer(bytes.data(), c.count, c.stride, in, c.length);
  else if (c.mode == "TRIANGLES" && index_size && c.count % 3 == 0)
    status = meshopt_decodeIndexBuffer(bytes.data(), c.count, c.stride, in, c.length);
  else if (c.mode == "INDICES" && index_size)
    status = meshopt_decodeIndexSequence(bytes.data(), c.count, c.stride, in, c.length);
  else
    throw Error(path, what + "has mode " + c.mode + " with byteStride " + std::to_string(c.stride));
  if (status != 0) throw Error(path, what + "does not decode");
  if (c.mode == "ATTRIBUTES") unfilter(bytes, c, path, what);
  return bytes;
}

void erase_name(std::vector<std::string>& names, const std::string& name) {
  names.erase(std::remove(names.begin(), names.end(), name), names.end());
}

}  // namespace

bool stand_in_fallback_buffers(nlohmann::json& json) {
  if (!json.contains("buffers") || !json["buffers"].is_array()) return false;
  bool changed = false;
  for (auto& buffer : json["buffers"]) {
    if (!buffer.is_object() || buffer.contains("uri")) continue;
    const auto ext = buffer.value("extensions", nlohmann::json::object());
    if (!ext.is_object() || !ext.contains(kMeshoptExtension) || !ext[kMeshoptExtension].is_object() ||
        ext[kMeshoptExtension].value("fallback", false) != true)
      continue;
    buffer["extensions"][kMeshoptExtension]["byteLength"] = buffer.value("byteLength", 0);  // for decode_meshopt
    buffer["uri"] = "data:application/octet-stream;base64,AAAA";
    buffer["byteLength"] = 3;
    changed = true;
  }
  return changed;
}

void forget_view_compression(nlohmann::json& json) {
  if (!json.is_object() || !json.contains("bufferViews") || !json["bufferViews"].is_array()) return;
  for (auto& view : json["bufferViews"]) {
    if (!view.is_object() || !view.contains("extensions") || !view["extensions"].is_object()) continue;
    view["extensions"].erase(kMeshoptExtension);
    if (view["extensions"].empty()) view.erase("extensions");
  }
}

// Each fallback stand-in becomes its declared size in zeros.
void size_fallback_buffers(tinygltf::Model& model, const std::string& path) {
  constexpr size_t kMaxFallbackBytes = size_t{1} << 30;
  for (size_t b = 0; b < model.buffers.size(); ++b) {
    auto& buffer = model.buffers[b];
    if (!buffer.extensions.count(kMeshoptExtension)) continue;
    const size_t declared = size_member(buffer.extensions.at(kMeshoptExtension), "byteLength");
    if (declared == 0) continue;  // not a stand-in
    if (declared > kMaxFallbackBytes)
      throw Error(path, "buffer " + std::to_string(b) + ": fallback buffer larger than 1 GiB");
    buffer.data.assign(declared, 0);
  }
}

void decode_meshopt(tinygltf::Model& model, const std::string& path) {
  size_fallback_buffers(model, path);
  for (size_t v = 0; v < model.bufferViews.size(); ++v) {
    tinygltf::BufferView& view = model.bufferViews[v];
    if (!view.extensions.count(kMeshoptExtension)) continue;
    const std::string what = "buffer view " + std::to_string(v) + ": " + kMeshoptExtension + " data ";
    const std::vector<unsigned char> bytes =
        decoded(model, described(view.extensions.at(kMeshoptExtension), path, what), path, what);
    if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size()) ||
        bytes.size() > view.byteLength)
      throw Error(path, what + "does not fit its buffer view");
    auto& data = model.buffers[view.buffer].data;
    if (view.byteOffset > data.size() || bytes.size() > data.size() - view.byteOffset)
      throw Error(path, what + "does not fit the buffer of its view");
    std::memcpy(data.data() + view.byteOffset, bytes.data(), bytes.size());
    view.extensions.erase(kMeshoptExtension);
  }
  for (auto& buffer : model.buffers) buffer.extensions.erase(kMeshoptExtension);
  erase_name(model.extensionsUsed, kMeshoptExtension);
  erase_name(model.extensionsRequired, kMeshoptExtension);
}

}  // namespace sk
