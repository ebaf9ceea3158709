// glTF 2.0 (.gltf / .glb) documents: welded vertices, recovered quads, morph targets as sculpts,
// and a writer that keeps the input scene and its vertex layout.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "core/io/io.h"
#include "core/mesh/document.h"

namespace sk {

// Inputs: path of a .gltf or .glb file. Output: document (see load_document). Throws sk::Error.
Document read_gltf(const std::string& path);

// Inputs: document (world space), binary (.glb) or text (.gltf, buffers embedded), options;
// `path` for messages and relative image URIs. Output: the file's bytes. Documents read from glTF
// are written back losslessly: the file's JSON outside the edit is the input's, unedited
// accessors keep their data and encoding, edited ones are written over theirs, a mesh keeps its
// targets in their order and new ones are appended (weights and `weights` animations follow),
// replaced data leaves the buffers, Draco input is written uncompressed. A shared mesh takes the
// edited instance; instances edited differently follow options.instances (first: one line in
// `warnings` per mesh naming the file). Documents read from OBJ with UVs, normals or material
// groups keep them (one primitive per group). Others become a one-mesh scene in FB_ngon_encoding
// fan order.
//
// The bytes come in pieces, so that a .glb's binary chunk is written from the written model's
// buffer and never joined with the rest of the file in memory.
struct GltfFileBytes {
  std::string head;                   // .gltf: the whole file; .glb: header, JSON chunk, binary chunk header
  std::vector<unsigned char> binary;  // .glb: the binary chunk's data
  std::string tail;                   // .glb: the binary chunk's padding
  // The pieces in file order, views into this object.
  std::vector<std::string_view> pieces() const;
};
GltfFileBytes format_gltf(const Document& doc, bool binary, const SaveOptions& options, const std::string& path,
                          std::vector<std::string>& warnings);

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
