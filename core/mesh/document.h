// A document: one character's rest mesh, its ordered named sculpts, and what is needed to write the
// file back the way it came in (OBJ side lines, glTF scene + weld map).
//
// A sculpt is a full shape (same row count as rest) stored as the rows where it differs from the
// rest (core/mesh/sculpt_shape.h); the glTF layer converts to and from morph-target deltas at the
// file boundary.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/sculpt_shape.h"

namespace sk {

struct Sculpt {
  std::string name;
  SculptShape shape;  // against the document's rest
};

enum class FileFormat { obj, gltf, glb, usd };

// Opaque per-format state that lets a writer reproduce the input file (defined by the IO modules).
struct ObjSource;
struct GltfSource;
struct UsdSource;

struct Document {
  std::string path;  // the file it was loaded from ("" for generated documents)
  FileFormat format = FileFormat::obj;
  TopologyPtr topology;
  Positions rest;
  std::vector<Sculpt> sculpts;
  std::vector<std::string> warnings;  // non-fatal problems found while loading
  std::shared_ptr<const ObjSource> obj;
  std::shared_ptr<const GltfSource> gltf;
  std::shared_ptr<const UsdSource> usd;

  int num_vertices() const { return static_cast<int>(rest.rows()); }
  // Sculpt `index`'s full shape (a dense copy) and its replacement by a full shape. Writing `rest`
  // directly moves every sculpt's unmoved rows with it; set_rest keeps the sculpts' shapes.
  Positions sculpt_positions(int index) const;
  void set_sculpt_positions(int index, const Positions& full);
  void add_sculpt(std::string name, const Positions& full);
  void set_rest(const Positions& new_rest);
  // Index of the sculpt with this name, or -1.
  int find_sculpt(const std::string& name) const;
};

// Every sculpt's full shape (dense copies), in document order.
std::vector<Positions> sculpt_shapes(const Document& doc);

}  // namespace sk
