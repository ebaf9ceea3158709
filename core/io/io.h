// Loading and saving documents: OBJ (lossless quads) and glTF 2.0 (.gltf/.glb, morph targets).
// Every failure throws sk::Error naming the file; writes are atomic (temp file + rename).
#pragma once
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/mesh/document.h"

namespace sk {

// The extension of `path`, lower-cased, with its dot (".glb"); "" when there is none.
std::string lower_extension(const std::string& path);

// Inputs: path ending in .obj, .gltf, .glb or a USD extension (core/io/usd_bridge.h). Output: document with welded
// vertices (glTF), quads recovered where unambiguous, morph targets as named full-position
// sculpts. Non-fatal problems go to Document::warnings.
Document load_document(const std::string& path);

// Inputs: a rest file and sculpt files of the same connectivity (any format load_document reads;
// the usual case is one OBJ per sculpt). Output: the rest document with one sculpt per file, in
// order, named after the file's stem. Throws sk::Error naming the first sculpt file whose
// connectivity differs from the rest, or whose name repeats another's.
Document load_sculpt_set(const std::string& rest_path, const std::vector<std::string>& sculpt_paths);

// glTF: what a write does with a shared mesh whose instances the document edits differently.
enum class GltfInstances {
  first,   // the first edited instance in scene order is written, with one warning (tools)
  refuse,  // sk::Error naming the mesh, the nodes and the shape (a painted selection)
  split,   // each instance edited differently from the first becomes a mesh of its own
};

// GltfInstances::refuse: what the write refused, for a front end to ask whether to split.
class InstanceConflictError : public Error {
 public:
  InstanceConflictError(std::string where, std::string problem, std::string mesh, std::vector<std::string> nodes,
                        std::string shape)
      : Error(std::move(where), std::move(problem)), mesh(std::move(mesh)), nodes(std::move(nodes)), shape(std::move(shape)) {}
  std::string mesh;                // the shared mesh
  std::vector<std::string> nodes;  // the instances edited differently, as labelled in the message
  std::string shape;               // the first shape they disagree on
};

struct SaveOptions {
  bool normal_deltas = false;      // glTF: also write NORMAL morph deltas
  GltfInstances instances = GltfInstances::first;
  bool sparse = false;             // glTF: sparse accessors for targets that move few vertices
  bool allow_overwrite_input = false;  // refuse to replace doc.path unless set
  bool usd_layer = false;  // USD: write the edit as an override layer sublayering the input
};

// Writes the document to `path`; the format follows the extension (.obj writes the rest shape
// with the input's side lines preserved; .gltf/.glb write rest + sculpts as morph targets and keep
// the rest of the input scene). Throws sk::Error when path is the input file and
// allow_overwrite_input is false. Returns the write's warnings, one line each naming `path` (a
// glTF mesh shared by instances edited differently, with GltfInstances::first: the first
// instance's edit is written).
std::vector<std::string> save_document(const Document& doc, const std::string& path,
                                       const SaveOptions& options = {});

// Writes one shape as an OBJ in the document's own layout: for an OBJ-loaded document only the
// `v` lines change (vt/vn/g/o/usemtl/mtllib/f preserved byte for byte); otherwise a plain OBJ of
// the document's polygons.
void write_obj_shape(const Document& doc, const Positions& positions, const std::string& path);

}  // namespace sk
