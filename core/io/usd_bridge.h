// USD stages (.usd/.usda/.usdc/.usdz) through Pixar's usd-core, which ships no C++ headers: a
// helper process (app/python/sculptkit/usd_helper.py on the Python that has usd-core) reads and
// writes them, and binary payloads in temporary files carry the arrays. Only USD paths start it,
// so glTF/OBJ never touch Python.
//
// Payload layout (little endian; str = u32 byte count + UTF-8, array = u32 rows + raw rows):
//   read  (helper → C++): "SKUSD001", u32 parts × {str prim path, u32 instanced, u32 points,
//         i32 array face counts, i32 array face indices}, f64×3 array rest, u32 sculpts ×
//         {str name, i32 array moved rows, f64×3 array their positions}, u32 notes × str
//   write (C++ → helper): "SKUSD001", str mode (edit|layer|new), str input, str output,
//         f64×3 array rest, u32 sculpts × {str name, f64×3 array}, u32 parts × {str name,
//         u32 first vertex, u32 vertex count}, i32 array face counts, i32 array face indices
// Positions are in world space; a part's vertices are its mesh's points, parts concatenated.
#pragma once
#include <string>
#include <vector>

#include "core/io/io.h"
#include "core/mesh/document.h"

namespace sk {

// One mesh instance of a USD document: its (instance proxy) prim path and document vertices.
struct UsdPartInfo {
  std::string prim;
  int first_vertex = 0, vertex_count = 0;
  bool instanced = false;  // an instance proxy (edits become overrides that de-instance it)
};

struct UsdSource {
  std::vector<UsdPartInfo> parts;
  std::vector<std::string> notes;  // one line per inbetween shape, kept untouched
};

// True for .usd, .usda, .usdc and .usdz (case-insensitive).
bool is_usd_path(const std::string& path);

// Inputs: a USD file. Output: every UsdGeomMesh under the default prim in world space (skinned
// meshes in bind space), one part per instance, blend shapes as full-position sculpts.
// Throws sk::Error with the helper's line (file, prim path, problem).
Document read_usd(const std::string& path);

// Writes `doc` to the USD file `path` (atomic): an edit of the stage it was read from (only the
// changed points, offsets and pointIndices, plus new blend shapes), or with `layer` a sparse
// override layer sublayering it; a document not read from USD becomes a new stage, one mesh per
// part. Throws sk::Error.
void write_usd(const Document& doc, const std::string& path, bool layer);

// The document's USD parts in traversal order (empty for a document not read from USD).
std::vector<UsdPartInfo> usd_parts(const Document& doc);

// The load's notes (inbetweens kept untouched), empty for a document not read from USD.
std::vector<std::string> usd_notes(const Document& doc);

}  // namespace sk
