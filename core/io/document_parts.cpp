#include "core/io/document_parts.h"

#include <algorithm>
#include <filesystem>

#include "core/io/gltf.h"

namespace sk {

std::vector<Part> document_parts(const Document& doc) {
  std::vector<Part> parts;
  for (const GltfPartInfo& info : gltf_parts(doc))
    parts.push_back({info.node, info.mesh, info.first_vertex, info.vertex_count, {}});
  if (parts.empty()) {
    const std::string name = doc.path.empty() ? "mesh" : std::filesystem::path(doc.path).stem().string();
    Part whole{name, name, 0, doc.num_vertices(), {}};
    for (const Sculpt& s : doc.sculpts) whole.sculpts.push_back(s.name);
    return {whole};
  }
  for (size_t s = 0; s < doc.sculpts.size(); ++s)
    for (const std::string& mesh : gltf_meshes_with_sculpt(doc, static_cast<int>(s)))
      for (Part& part : parts)
        if (part.mesh == mesh) part.sculpts.push_back(doc.sculpts[s].name);
  return parts;
}

}  // namespace sk
