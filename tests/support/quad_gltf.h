// A small valid glTF for the bad-input tests to corrupt: a unit quad (two triangles over four
// vertices) with one morph target "lift", as JSON and its binary buffer.
// Buffer layout: [0,12) u16 indices, [12,16) padding, [16,64) POSITION, [64,112) target deltas.
#pragma once
#include <initializer_list>
#include <string>

#include <nlohmann/json.hpp>

namespace sk::test {

struct Gltf {
  nlohmann::json doc;
  std::string bin;
};

// Appends the raw bytes of `values`.
template <typename T>
void append(std::string& bytes, std::initializer_list<T> values) {
  for (T v : values) bytes.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

Gltf quad_gltf();

// .gltf text with the buffer embedded as a data URI (unless the case already set a uri).
std::string gltf_text(Gltf g);

// .glb bytes: 12-byte header, JSON chunk, BIN chunk (both padded to 4 bytes).
std::string glb_bytes(const Gltf& g);

}  // namespace sk::test
