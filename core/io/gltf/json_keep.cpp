#include "core/io/gltf/json_keep.h"

#include <cstdint>
#include <cstring>

#include "core/base/error.h"

namespace sk {
namespace {

using nlohmann::json;

json keep(const json& input, const json& before, const json& after) {
  if (before == after) return input;
  if (input.is_object() && before.is_object() && after.is_object()) {
    json out = json::object();
    for (const auto& [key, value] : after.items()) {
      const bool was_serialised = before.contains(key), was_there = input.contains(key);
      if (was_serialised && was_there) out[key] = keep(input[key], before[key], value);
      else if (!was_serialised || before[key] != value) out[key] = value;  // new, or changed from a default
    }
    for (const auto& [key, value] : input.items())
      if (!before.contains(key) && !after.contains(key)) out[key] = value;  // unknown to the serialiser
    return out;
  }
  if (input.is_array() && before.is_array() && after.is_array()) {
    json out = json::array();
    for (size_t i = 0; i < after.size(); ++i)
      out.push_back(i < before.size() && i < input.size() ? keep(input[i], before[i], after[i]) : after[i]);
    return out;
  }
  return after;
}

uint32_t read_u32(std::string_view bytes, size_t at) {
  uint32_t v = 0;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;
}

void append_u32(std::string& out, uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); }

// The input mesh whose copy mesh `m` of `after` is: a mesh past the input's that a node shows in
// place of its input mesh (split off a shared one); −1 for any other.
int split_source(const json& input, const json& after, size_t m) {
  const json& nodes = after.value("nodes", json::array());
  const json& input_nodes = input.value("nodes", json::array());
  for (size_t n = 0; n < nodes.size() && n < input_nodes.size(); ++n)
    if (nodes[n].value("mesh", -1) == static_cast<int>(m) && input_nodes[n].contains("mesh"))
      return input_nodes[n]["mesh"].get<int>();
  return -1;
}

}  // namespace

nlohmann::json keep_input_json(const json& input, const json& before, const json& after) {
  json out = keep(input, before, after);
  if (after.contains("buffers")) out["buffers"] = after["buffers"];
  const size_t had = input.contains("meshes") && before.contains("meshes") ? input["meshes"].size() : 0;
  for (size_t m = had; m < out.value("meshes", json::array()).size(); ++m) {
    const int s = split_source(input, after, m);
    if (s >= 0 && s < static_cast<int>(had) && s < static_cast<int>(before["meshes"].size()))
      out["meshes"][m] = keep(input["meshes"][s], before["meshes"][s], after["meshes"][m]);
  }
  return out;
}

GltfChunks split_gltf(std::string_view bytes, const std::string& where) {
  if (bytes.size() < 4 || bytes.compare(0, 4, "glTF") != 0) return {bytes, {}};
  if (bytes.size() < 20) throw Error(where, "GLB header truncated");
  const size_t json_length = read_u32(bytes, 12);
  if (json_length > bytes.size() - 20) throw Error(where, "GLB JSON chunk truncated");
  GltfChunks chunks{bytes.substr(20, json_length), {}};
  const size_t bin = 20 + json_length;
  if (bytes.size() >= bin + 8) {
    const size_t length = read_u32(bytes, bin);
    if (length > bytes.size() - bin - 8) throw Error(where, "GLB binary chunk truncated");
    chunks.binary = bytes.substr(bin + 8, length);
  }
  return chunks;
}

GlbFrame glb_frame(std::string_view json, size_t binary_size) {
  const auto padded = [](size_t size) { return (size + 3) / 4 * 4; };
  const size_t total = 12 + 8 + padded(json.size()) + (binary_size == 0 ? 0 : 8 + padded(binary_size));
  GlbFrame frame{"glTF", std::string(padded(binary_size) - binary_size, '\0')};
  std::string& out = frame.head;
  append_u32(out, 2);
  append_u32(out, static_cast<uint32_t>(total));
  append_u32(out, static_cast<uint32_t>(padded(json.size())));
  append_u32(out, 0x4E4F534Au);  // "JSON"
  out += json;
  out.append(padded(json.size()) - json.size(), ' ');
  if (binary_size > 0) {
    append_u32(out, static_cast<uint32_t>(padded(binary_size)));
    append_u32(out, 0x004E4942u);  // "BIN\0"
  }
  return frame;
}

std::string join_glb(std::string_view json, std::string_view binary) {
  const GlbFrame frame = glb_frame(json, binary.size());
  std::string out;
  out.reserve(frame.head.size() + binary.size() + frame.tail.size());
  out += frame.head;
  out += binary;
  out += frame.tail;
  return out;
}

}  // namespace sk
