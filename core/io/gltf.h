// glTF 2.0 (.gltf / .glb) documents: welded vertices, recovered quads, morph targets as sculpts,
// and a writer that keeps the input scene and its vertex layout.
#pragma once
#include <string>
#include <vector>

#include "core/io/io.h"
#include "core/mesh/document.h"

namespace sk {

// Inputs: path of a .gltf or .glb file. Output: document (see load_document). Throws sk::Error.
Document read_gltf(const std::string& path);

// Inputs: document (world space), binary (.glb) or text (.gltf, buffers embedded), options;
// `path` for messages and relative image URIs. Output: the file's bytes. Documents read from glTF
// keep their scene (materials, textures, skins, nodes, animations, extras) and vertex layout; the
// edits go back to each mesh's space, a mesh carries the targets it had plus the sculpts that
// move it, and a shared mesh takes the edited instance (instances edited differently: the first
// in scene order wins, with one line in `warnings` per mesh naming the file). Documents read from
// OBJ with UVs, normals or material groups keep them (one primitive per group). Others
// become a one-mesh scene in FB_ngon_encoding fan order. Every POSITION accessor gets min/max,
// every primitive mode 4, the mesh extras.targetNames and accessor names; kept targets keep their
// weights, new ones get 0.
std::string format_gltf(const Document& doc, bool binary, const SaveOptions& options,
                        const std::string& path, std::vector<std::string>& warnings);

// One mesh instance of a glTF document: which node shows which mesh, and its document vertices.
struct GltfPartInfo {
  std::string node, mesh;  // names as in the file ("node N" / "mesh N" when unnamed)
  int first_vertex = 0, vertex_count = 0;
  bool mirrored = false;  // its world matrix has a negative determinant
};

// The document's parts in scene order (empty for a document not read from glTF).
std::vector<GltfPartInfo> gltf_parts(const Document& doc);

// Names of the meshes that carry sculpt `sculpt` of the document: those that had the target in
// the file, and those on which the sculpt moves a vertex (the meshes a write gives the target).
std::vector<std::string> gltf_meshes_with_sculpt(const Document& doc, int sculpt);

// Vertices over all triangle primitives of the file before welding; 0 for a document not read
// from glTF.
int gltf_file_vertex_count(const Document& doc);

}  // namespace sk
