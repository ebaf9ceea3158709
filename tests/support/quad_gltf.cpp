#include "tests/support/quad_gltf.h"

#include <cstdint>

namespace sk::test {

using json = nlohmann::json;

namespace {

// Standard base64 (RFC 4648) with padding, for data URIs.
std::string base64(const std::string& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t chunk = static_cast<uint8_t>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) chunk |= static_cast<uint8_t>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) chunk |= static_cast<uint8_t>(bytes[i + 2]);
    out += alphabet[(chunk >> 18) & 63];
    out += alphabet[(chunk >> 12) & 63];
    out += i + 1 < bytes.size() ? alphabet[(chunk >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? alphabet[chunk & 63] : '=';
  }
  return out;
}

}  // namespace

Gltf quad_gltf() {
  Gltf g;
  append<uint16_t>(g.bin, {0, 1, 2, 0, 2, 3, 0, 0});
  append<float>(g.bin, {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
  append<float>(g.bin, {0, 0, 0.5f, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  g.doc = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"meshes",
       {{{"primitives",
          {{{"attributes", {{"POSITION", 1}}},
            {"indices", 0},
            {"mode", 4},
            {"targets", {{{"POSITION", 2}}}}}}},
         {"weights", {0}},
         {"extras", {{"targetNames", {"lift"}}}}}}},
      {"accessors",
       {{{"bufferView", 0}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}},
        {{"bufferView", 1},
         {"componentType", 5126},
         {"count", 4},
         {"type", "VEC3"},
         {"min", {0, 0, 0}},
         {"max", {1, 1, 0}}},
        {{"bufferView", 2},
         {"componentType", 5126},
         {"count", 4},
         {"type", "VEC3"},
         {"min", {0, 0, 0}},
         {"max", {0, 0, 0.5}}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 12}},
        {{"buffer", 0}, {"byteOffset", 16}, {"byteLength", 48}},
        {{"buffer", 0}, {"byteOffset", 64}, {"byteLength", 48}}}},
      {"buffers", {{{"byteLength", 112}}}},
  };
  return g;
}

std::string gltf_text(Gltf g) {
  json& buffer = g.doc["buffers"][0];
  if (!buffer.contains("uri"))
    buffer["uri"] = "data:application/octet-stream;base64," + base64(g.bin);
  return g.doc.dump();
}

std::string glb_bytes(const Gltf& g) {
  std::string json_chunk = g.doc.dump();
  json_chunk.append((4 - json_chunk.size() % 4) % 4, ' ');
  std::string bin = g.bin;
  bin.append((4 - bin.size() % 4) % 4, '\0');
  std::string out = "glTF";
  append<uint32_t>(out, {2, static_cast<uint32_t>(12 + 8 + json_chunk.size() + 8 + bin.size())});
  append<uint32_t>(out, {static_cast<uint32_t>(json_chunk.size()), 0x4E4F534Au});  // "JSON"
  out += json_chunk;
  append<uint32_t>(out, {static_cast<uint32_t>(bin.size()), 0x004E4942u});  // "BIN\0"
  out += bin;
  return out;
}

}  // namespace sk::test
