// The glTF writer: sculpts become morph targets, the rest of the input scene is kept.
#pragma once
#include <string>

#include "document.h"
#include "io.h"

namespace sk {

// Inputs: document, binary (.glb) or text (.gltf, buffers embedded), options; `path` for
// messages and relative image URIs. Output: the file's bytes. Documents read from glTF keep
// their scene (materials, textures, skins, nodes, animations, extras) and vertex layout; others
// become a one-mesh scene in FB_ngon_encoding fan order. Every POSITION accessor gets min/max,
// every primitive mode 4, the mesh extras.targetNames, accessor names and weights 0.
std::string format_gltf(const Document& doc, bool binary, const SaveOptions& options,
                        const std::string& path);

}  // namespace sk
