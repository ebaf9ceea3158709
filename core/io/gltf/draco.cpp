#include "core/io/gltf/draco.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include <draco/compression/decode.h>

#include "core/base/error.h"

namespace sk {
namespace {

std::string where_in(int mesh, int primitive) {
  return "mesh " + std::to_string(mesh) + " primitive " + std::to_string(primitive) + ": Draco stream ";
}

// Appends bytes as a new view of buffer 0 (4-byte aligned); returns its index.
int append_view(tinygltf::Model& model, const std::vector<unsigned char>& bytes, int target) {
  if (model.buffers.empty()) model.buffers.emplace_back();
  auto& data = model.buffers[0].data;
  data.resize((data.size() + 3) / 4 * 4, 0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = data.size();
  view.byteLength = bytes.size();
  view.target = target;
  data.insert(data.end(), bytes.begin(), bytes.end());
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size()) - 1;
}

// Per point, the attribute's values as T; the accessor's min/max, where it has them, become those
// of the decoded values (the declared ones are the encoder's input, before quantization).
template <typename T>
std::vector<unsigned char> converted(const draco::Mesh& mesh, const draco::PointAttribute& attribute, int components,
                                     tinygltf::Accessor& accessor) {
  std::vector<unsigned char> bytes(mesh.num_points() * components * sizeof(T));
  std::vector<T> value(static_cast<size_t>(components));
  const bool bounds = !accessor.minValues.empty() || !accessor.maxValues.empty();
  if (bounds) accessor.minValues.assign(components, 0.0), accessor.maxValues.assign(components, 0.0);
  for (draco::PointIndex p(0); p < mesh.num_points(); ++p) {
    attribute.ConvertValue<T>(attribute.mapped_index(p), static_cast<int8_t>(components), value.data());
    std::memcpy(&bytes[p.value() * components * sizeof(T)], value.data(), components * sizeof(T));
    for (int c = 0; bounds && c < components; ++c) {
      const double v = static_cast<double>(value[c]);
      accessor.minValues[c] = p.value() == 0 ? v : std::min(accessor.minValues[c], v);
      accessor.maxValues[c] = p.value() == 0 ? v : std::max(accessor.maxValues[c], v);
    }
  }
  return bytes;
}

// One decoded attribute in its accessor's component type, per point.
std::vector<unsigned char> attribute_bytes(const draco::Mesh& mesh, const draco::PointAttribute& attribute,
                                           tinygltf::Accessor& accessor, const std::string& path,
                                           const std::string& what) {
  const int components = tinygltf::GetNumComponentsInType(accessor.type);
  if (components <= 0) throw Error(path, what + "attribute has an unknown accessor type");
  switch (accessor.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return converted<float>(mesh, attribute, components, accessor);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return converted<uint8_t>(mesh, attribute, components, accessor);
    case TINYGLTF_COMPONENT_TYPE_BYTE: return converted<int8_t>(mesh, attribute, components, accessor);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return converted<uint16_t>(mesh, attribute, components, accessor);
    case TINYGLTF_COMPONENT_TYPE_SHORT: return converted<int16_t>(mesh, attribute, components, accessor);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return converted<uint32_t>(mesh, attribute, components, accessor);
    default: throw Error(path, what + "attribute has an unknown component type");
  }
}

std::unique_ptr<draco::Mesh> decoded_mesh(const tinygltf::Model& model, int view_index, const std::string& path,
                                          const std::string& what) {
  if (view_index < 0 || view_index >= static_cast<int>(model.bufferViews.size()))
    throw Error(path, what + "refers to a missing buffer view");
  const tinygltf::BufferView& view = model.bufferViews[view_index];
  if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size()) ||
      view.byteOffset + view.byteLength > model.buffers[view.buffer].data.size())
    throw Error(path, what + "lies outside its buffer");
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(model.buffers[view.buffer].data.data() + view.byteOffset), view.byteLength);
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok()) throw Error(path, what + "does not decode (" + decoded.status().error_msg_string() + ")");
  return std::move(decoded).value();
}

void decode_primitive(tinygltf::Model& model, tinygltf::Primitive& prim, const std::string& path,
                      const std::string& what) {
  const tinygltf::Value& extension = prim.extensions.at(kDracoExtension);
  if (!extension.Has("bufferView") || !extension.Get("bufferView").IsInt() || !extension.Has("attributes") ||
      !extension.Get("attributes").IsObject())
    throw Error(path, what + "extension lacks bufferView or attributes");
  const auto mesh = decoded_mesh(model, extension.Get("bufferView").Get<int>(), path, what);
  const tinygltf::Value& ids = extension.Get("attributes");
  for (const std::string& name : ids.Keys()) {
    const auto it = prim.attributes.find(name);
    if (it == prim.attributes.end() || it->second < 0 || it->second >= static_cast<int>(model.accessors.size()))
      throw Error(path, what + "attribute " + name + " has no accessor");
    const draco::PointAttribute* attribute =
        ids.Get(name).IsInt() ? mesh->GetAttributeByUniqueId(static_cast<uint32_t>(ids.Get(name).Get<int>())) : nullptr;
    tinygltf::Accessor& accessor = model.accessors[it->second];
    if (!attribute || accessor.count != mesh->num_points())
      throw Error(path, what + "attribute " + name + " does not match its accessor");
    accessor.bufferView = append_view(model, attribute_bytes(*mesh, *attribute, accessor, path, what + name + " "),
                                      TINYGLTF_TARGET_ARRAY_BUFFER);
    accessor.byteOffset = 0;
  }
  if (prim.indices >= 0 && prim.indices < static_cast<int>(model.accessors.size())) {
    std::vector<unsigned char> bytes(mesh->num_faces() * 12);
    for (draco::FaceIndex f(0); f < mesh->num_faces(); ++f)
      for (int c = 0; c < 3; ++c) {
        const uint32_t v = mesh->face(f)[c].value();
        std::memcpy(&bytes[(f.value() * 3 + c) * 4], &v, 4);
      }
    tinygltf::Accessor& indices = model.accessors[prim.indices];
    if (!indices.minValues.empty() || !indices.maxValues.empty()) {
      uint32_t low = UINT32_MAX, high = 0;
      for (size_t k = 0; k < bytes.size(); k += 4) {
        uint32_t v = 0;
        std::memcpy(&v, &bytes[k], 4);
        low = std::min(low, v), high = std::max(high, v);
      }
      indices.minValues = {static_cast<double>(bytes.empty() ? 0 : low)};
      indices.maxValues = {static_cast<double>(high)};
    }
    indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    indices.count = mesh->num_faces() * 3;
    indices.byteOffset = 0;
    indices.bufferView = append_view(model, bytes, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  }
  prim.extensions.erase(kDracoExtension);
}

void erase_name(std::vector<std::string>& names, const std::string& name) {
  names.erase(std::remove(names.begin(), names.end(), name), names.end());
}

}  // namespace

std::vector<int> decode_draco(tinygltf::Model& model, const std::string& path) {
  std::vector<int> streams;
  for (size_t m = 0; m < model.meshes.size(); ++m)
    for (size_t p = 0; p < model.meshes[m].primitives.size(); ++p) {
      tinygltf::Primitive& prim = model.meshes[m].primitives[p];
      if (!prim.extensions.count(kDracoExtension)) continue;
      const tinygltf::Value& extension = prim.extensions.at(kDracoExtension);
      if (extension.Has("bufferView") && extension.Get("bufferView").IsInt())
        streams.push_back(extension.Get("bufferView").Get<int>());
      decode_primitive(model, prim, path, where_in(static_cast<int>(m), static_cast<int>(p)));
    }
  erase_name(model.extensionsUsed, kDracoExtension);
  erase_name(model.extensionsRequired, kDracoExtension);
  std::sort(streams.begin(), streams.end());
  streams.erase(std::unique(streams.begin(), streams.end()), streams.end());
  return streams;
}

}  // namespace sk
