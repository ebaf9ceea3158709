#include "core/io/document_parts.h"

#include <algorithm>
#include <filesystem>

#include "core/io/gltf/gltf.h"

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

std::vector<Part> recorded_parts(const Document& doc, const std::vector<Part>& recorded) {
  std::vector<Part> parts = recorded;
  for (Part& part : parts) part.sculpts.clear();
  for (size_t s = 0; s < doc.sculpts.size(); ++s) {
    const Sculpt& sculpt = doc.sculpts[s];
    const Positions positions = doc.sculpt_positions(static_cast<int>(s));
    PartMask carries(recorded.size());
    for (size_t p = 0; p < recorded.size(); ++p) {
      const Part& part = recorded[p];
      const auto& had = part.sculpts;
      carries[p] = std::find(had.begin(), had.end(), sculpt.name) != had.end() ||
                   positions.middleRows(part.first_vertex, part.vertex_count) !=
                       doc.rest.middleRows(part.first_vertex, part.vertex_count);
    }
    carries = whole_meshes(recorded, std::move(carries));
    for (size_t p = 0; p < parts.size(); ++p)
      if (carries[p]) parts[p].sculpts.push_back(sculpt.name);
  }
  return parts;
}

}  // namespace sk
