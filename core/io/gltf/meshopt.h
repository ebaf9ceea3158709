// Reading EXT_meshopt_compression: compressed buffer views decoded into their (fallback) buffers,
// so the rest of sculptkit (and the writer) sees an uncompressed file.
#pragma once
#include <string>

#include <nlohmann/json_fwd.hpp>
#include <tiny_gltf.h>

namespace sk {

inline constexpr const char* kMeshoptExtension = "EXT_meshopt_compression";

// tinygltf refuses a buffer without uri outside a .glb's first one, as fallback buffers have them.
// Inputs: the file's JSON. Output: each such fallback buffer given a 3-byte stand-in, its declared
// byteLength noted in its extension (decode_meshopt gives it that size after loading); true when
// a buffer was changed.
bool stand_in_fallback_buffers(nlohmann::json& json);

// tinygltf does not serialise buffer view extensions, so a write cannot tell the decoding dropped
// them. Inputs: the file's JSON. Output: the extension gone from its buffer views.
void forget_view_compression(nlohmann::json& json);

// Inputs: model as tinygltf read it (buffers loaded), path for messages. Output: every buffer view
// carrying the extension holds its decoded bytes (modes ATTRIBUTES / TRIANGLES / INDICES, filters
// NONE / OCTAHEDRAL / QUATERNION / EXPONENTIAL) in its own buffer (a stand-in at its declared size); the
// extension leaves the views, the buffers, extensionsUsed and extensionsRequired. The compressed
// bytes stay in their buffer, used by no view. Throws sk::Error(path, …) when a view does not decode.
void decode_meshopt(tinygltf::Model& model, const std::string& path);

}  // namespace sk
