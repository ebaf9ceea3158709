// A document: one character's rest mesh, its ordered named sculpts, and what is needed to write the
// file back the way it came in (OBJ side lines, glTF scene + weld map).
//
// Sculpts are stored as FULL position sets (same row count as rest), never as deltas; the glTF
// layer converts to and from morph-target deltas at the file boundary.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"

namespace sk {

struct Sculpt {
  std::string name;
  Positions positions;  // full shape, rows = rest.rows()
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
  // Index of the sculpt with this name, or -1.
  int find_sculpt(const std::string& name) const;
};

}  // namespace sk
