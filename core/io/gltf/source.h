// What a glTF document keeps of its input file, so that a write reproduces the scene: the parsed
// model and how each primitive's vertices map to the welded document vertices. Internal to core/io.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <tiny_gltf.h>

#include "core/mesh/document.h"

namespace sk {

// One triangle primitive of one mesh instance and how its vertices map to document vertices.
struct GltfPrimitiveLayout {
  int mesh = -1, primitive = -1;
  int part = -1;                 // index into GltfSource::parts
  std::vector<int> to_document;  // per file vertex: document vertex, −1 if no triangle uses it
  Positions file_positions;      // the file's POSITION values (mesh space, kept for unused vertices)
};

// One mesh instance of the scene: a node showing a mesh, placed in the document (world space).
struct GltfPart {
  int node = -1;  // −1 when the file has no scene and the mesh is read at the origin
  int mesh = -1;
  Eigen::Matrix4d world = Eigen::Matrix4d::Identity();  // mesh space → document space
  int first_vertex = 0, vertex_count = 0;               // its document vertices
};

// Rows of float xyz, as glTF stores morph target deltas.
using FloatRows = Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct GltfSource {
  tinygltf::Model model;
  std::string json;                          // the input file's JSON, as it was
  // The model as tinygltf read it (buffers left out) once `model` differs from it (compressed
  // primitives decoded, a corrective's pose recorded in a mesh's extras), so that a write can
  // tell what changed; unset while `model` is as read. See keep_model_as_read.
  std::optional<tinygltf::Model> as_read;
  std::vector<int> compressed_views;  // the views that held compressed streams
  std::string folder;                        // input folder, for relative image URIs
  std::vector<GltfPrimitiveLayout> primitives;  // per part, per triangle primitive
  std::vector<GltfPart> parts;                  // scene order (depth first)
  std::vector<std::vector<std::string>> target_names;  // per model mesh, as read
  int file_vertex_count = 0;  // vertices over all triangle primitives before welding
};

// A mesh's welded shapes as the file holds them, in mesh space, decoded again from the model's
// buffers (as the read decoded them), so that a write can tell what changed: the rest and target
// `target`'s deltas (float, as the accessors hold them; a quantized target's dequantized values
// are rounded to float, the precision any write gives them). Errors name `path`.
Positions file_welded_rest(const GltfSource& source, int mesh);
FloatRows file_welded_deltas(const GltfSource& source, int mesh, int target, const std::string& path);

// Call before changing source.model: keeps the model as read (without buffer data) unless kept.
inline void keep_model_as_read(GltfSource& source) {
  if (source.as_read) return;
  source.as_read = source.model;
  for (auto& buffer : source.as_read->buffers) buffer.data.clear();
}

// Mesh extras key marking a mesh whose vertices are document vertices (no welding on read).
inline constexpr const char* kDocumentLayoutKey = "sculptkit_document_layout";
// Mesh extras key listing faces whose FB_ngon fan starts at their second vertex.
inline constexpr const char* kRotatedFacesKey = "sculptkit_rotated_faces";
// Vertex attribute of a document-layout mesh split at UV seams: each vertex's document vertex
// (float scalar, so the read welds the copies back into exactly the document's vertices).
inline constexpr const char* kDocumentVertexAttribute = "_SCULPTKIT_VERTEX";
// Mesh extras key: per written face (primitives in order), its document face, when material
// groups changed the order.
inline constexpr const char* kFaceOrderKey = "sculptkit_face_order";

}  // namespace sk
