// Reading KHR_draco_mesh_compression: Draco-compressed primitives decoded into plain accessors, so
// the rest of sculptkit (and the writer) sees an uncompressed file.
#pragma once
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace sk {

inline constexpr const char* kDracoExtension = "KHR_draco_mesh_compression";

// Inputs: model as tinygltf read it (buffers loaded), path for messages. Output: every primitive
// carrying the extension gets its attribute and index accessors filled from the decoded stream
// (new tightly packed views in buffer 0, indices as unsigned int), the extension leaves the
// primitives, extensionsUsed and extensionsRequired. Returns the buffer views that held the
// compressed streams (no accessor uses them any more). Throws sk::Error(path, …) when a stream
// does not decode or does not match its accessors.
std::vector<int> decode_draco(tinygltf::Model& model, const std::string& path);

}  // namespace sk
