// Writing a glTF's JSON as the input had it: only what the write changed is new, so defaults
// the serialiser fills in (`zfar: 0`, empty extras) and members it does not know stay as they were.
#pragma once
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace sk {

// Inputs: the input file's JSON; the serialisations (same serialiser) of the model as read
// (`before`) and as written (`after`). Output: `after`, where every value that serialises the
// same before and after is the input's own (a member the input did not have stays absent, one
// the serialiser does not know is kept). Buffers are always `after`'s (the write embeds them). A
// mesh split off a shared one (past the input's meshes, shown by a node in place of its input
// mesh) is kept likewise against that input mesh.
nlohmann::json keep_input_json(const nlohmann::json& input, const nlohmann::json& before,
                               const nlohmann::json& after);

// The JSON and binary chunks of GLB bytes (binary empty when there is none); the JSON of .gltf
// bytes. Views into `bytes`, which must outlive them. Throws sk::Error(where, …) on a truncated GLB.
struct GltfChunks {
  std::string_view json, binary;
};
GltfChunks split_gltf(std::string_view bytes, const std::string& where);

// The GLB framing of a JSON chunk and a binary chunk of `binary_size` bytes (none when 0), each
// padded to 4 bytes: the bytes before the binary chunk's data (header, JSON chunk padded with
// spaces, binary chunk header) and the zeros after it.
struct GlbFrame {
  std::string head, tail;
};
GlbFrame glb_frame(std::string_view json, size_t binary_size);

// GLB bytes of a JSON chunk and an optional binary chunk (glb_frame around `binary`).
std::string join_glb(std::string_view json, std::string_view binary);

}  // namespace sk
