// Recovering polygons from glTF triangle lists, and encoding polygons as triangle fans.
#pragma once
#include <array>
#include <vector>

#include "core/mesh/mesh.h"

namespace sk {

using Triangle = std::array<int, 3>;

// FB_ngon_encoding: consecutive triangles with the same first vertex, chained as a fan
// (a,b,c),(a,c,d),… form one polygon a,b,c,d,…. Broken chains and repeated vertices stay triangles.
std::vector<std::vector<int>> decode_ngon_fans(const std::vector<Triangle>& triangles);

// Without the extension: two triangles written consecutively become one quad only when they share
// exactly one edge with opposite orientation and form a convex quad whose two halves bend by at
// most 40° if they are written as a fan split, (a,b,c),(a,c,d) or (c,b,a),(d,c,a), and at most 1°
// otherwise; the scan then continues after the pair, otherwise the triangle is kept.
// `positions` may be a Map over a growing vertex buffer: it is read, never copied.
std::vector<std::vector<int>> pair_consecutive_triangles(const std::vector<Triangle>& triangles,
                                                         const Eigen::Ref<const Positions>& positions);

// Polygons as FB_ngon fans: each face fanned from its first vertex, or from its second when the
// previous face used the same anchor (the encoding needs distinct consecutive anchors); the
// faces that had to start elsewhere are listed in `rotated` (face index) so a reader can undo it.
std::vector<Triangle> encode_ngon_fans(const Topology& topology, std::vector<int>* rotated);

// The same encoding for the faces `faces` of the topology, in that order, as triangles of face
// corners (indices into Topology::face_vertices()); `rotated` lists positions in `faces`.
std::vector<Triangle> encode_ngon_fan_corners(const Topology& topology, const std::vector<int>& faces,
                                              std::vector<int>* rotated);

}  // namespace sk
