// What a glTF document keeps of its input file, so that a write reproduces the scene: the parsed
// model and how each primitive's vertices map to the welded document vertices. Internal to core/io.
#pragma once
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "core/mesh/document.h"

namespace sk {

// One triangle primitive of the file and how its vertices map to document vertices.
struct GltfPrimitiveLayout {
  int mesh = -1, primitive = -1;
  std::vector<int> to_document;  // per file vertex: document vertex, −1 if no triangle uses it
  Positions file_positions;      // the file's POSITION values (kept for unused vertices)
};

struct GltfSource {
  tinygltf::Model model;
  std::string folder;                        // input folder, for relative image URIs
  std::vector<GltfPrimitiveLayout> primitives;
  std::vector<std::vector<std::string>> target_names;  // per model mesh, as read
  int file_vertex_count = 0;  // vertices over all triangle primitives before welding
};

// Mesh extras key marking a mesh whose vertices are document vertices (no welding on read).
inline constexpr const char* kDocumentLayoutKey = "sculptkit_document_layout";
// Mesh extras key listing faces whose FB_ngon fan starts at their second vertex.
inline constexpr const char* kRotatedFacesKey = "sculptkit_rotated_faces";

}  // namespace sk
