// glTF 2.0 (.gltf / .glb) documents: welded vertices, recovered quads, morph targets as sculpts,
// and a writer that keeps the input scene and its vertex layout.
#pragma once
#include <string>

#include "core/io/io.h"
#include "core/mesh/document.h"

namespace sk {

// Inputs: path of a .gltf or .glb file. Output: document (see load_document). Throws sk::Error.
Document read_gltf(const std::string& path);

// Inputs: document, binary (.glb) or text (.gltf, buffers embedded), options; `path` for
// messages and relative image URIs. Output: the file's bytes. Documents read from glTF keep
// their scene (materials, textures, skins, nodes, animations, extras) and vertex layout; others
// become a one-mesh scene in FB_ngon_encoding fan order. Every POSITION accessor gets min/max,
// every primitive mode 4, the mesh extras.targetNames, accessor names and weights 0.
std::string format_gltf(const Document& doc, bool binary, const SaveOptions& options,
                        const std::string& path);

// Vertices over all triangle primitives of the file before welding; 0 for a document not read
// from glTF.
int gltf_file_vertex_count(const Document& doc);

}  // namespace sk
