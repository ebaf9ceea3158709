#include "core/io/gltf/quads.h"

#include <algorithm>
#include <cmath>

namespace sk {
namespace {

// How far the two halves of a recovered quad may bend (degrees). A quad an exporter split into a
// fan may be as bent as coarse modelled quads are; any other pair of triangles sharing an edge
// is merged only when flat, because curved triangle meshes (an ico-sphere eye) are full of such
// pairs, and treating them as quads changes what every tool computes on them.
constexpr double kMaxFanSplitBend = 40.0;
constexpr double kMaxOtherPairBend = 1.0;

bool distinct(const std::vector<int>& polygon) {
  std::vector<int> sorted = polygon;
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
}

// Quad x,s0,y,s1 when t0 = (…x, s0, s1…) and t1 holds the reversed edge s1→s0; empty otherwise.
std::vector<int> merge_pair(const Triangle& t0, const Triangle& t1) {
  for (int k = 0; k < 3; ++k) {
    const int s0 = t0[(k + 1) % 3], s1 = t0[(k + 2) % 3], x = t0[k];
    for (int j = 0; j < 3; ++j) {
      if (t1[(j + 1) % 3] == s1 && t1[(j + 2) % 3] == s0) {
        const int y = t1[j];
        if (y == x || y == s0 || y == s1) return {};
        return {x, s0, y, s1};
      }
    }
  }
  return {};
}

// True when t0, t1 are a quad a,b,c,d split along its diagonal a–c the way DCC exporters write it:
// (a,b,c),(a,c,d) (Blender's split), or the same with every triangle reversed, (c,b,a),(d,c,a).
bool is_fan_split(const Triangle& t0, const Triangle& t1) {
  return (t0[0] == t1[0] && t1[1] == t0[2]) || (t0[2] == t1[2] && t1[1] == t0[0]);
}

// A convex quad whose two halves, the triangles (x,s0,s1) and (y,s1,s0), bend by at most
// `max_bend_degrees`.
bool convex_and_flat(const std::vector<int>& quad, const Eigen::Ref<const Positions>& x,
                     double max_bend_degrees) {
  Eigen::Vector3d corner_normals[4];
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d p = x.row(quad[k]).transpose();
    const Eigen::Vector3d next = x.row(quad[(k + 1) % 4]).transpose();
    const Eigen::Vector3d prev = x.row(quad[(k + 3) % 4]).transpose();
    corner_normals[k] = (next - p).cross(prev - p);
    sum += corner_normals[k];
  }
  if (sum.norm() == 0.0) return false;
  for (const auto& n : corner_normals)
    if (n.dot(sum) <= 0.0) return false;  // reflex or degenerate corner
  // The two triangles are corners 0 and 2.
  const double cosine = corner_normals[0].normalized().dot(corner_normals[2].normalized());
  return cosine >= std::cos(max_bend_degrees * M_PI / 180.0);
}

}  // namespace

std::vector<std::vector<int>> decode_ngon_fans(const std::vector<Triangle>& triangles) {
  std::vector<std::vector<int>> faces;
  size_t i = 0;
  while (i < triangles.size()) {
    size_t j = i + 1;
    while (j < triangles.size() && triangles[j][0] == triangles[i][0] &&
           triangles[j][1] == triangles[j - 1][2])
      ++j;
    std::vector<int> polygon = {triangles[i][0], triangles[i][1], triangles[i][2]};
    for (size_t k = i + 1; k < j; ++k) polygon.push_back(triangles[k][2]);
    if (distinct(polygon)) {
      faces.push_back(std::move(polygon));
    } else {
      for (size_t k = i; k < j; ++k)
        faces.push_back({triangles[k][0], triangles[k][1], triangles[k][2]});
    }
    i = j;
  }
  return faces;
}

std::vector<std::vector<int>> pair_consecutive_triangles(const std::vector<Triangle>& triangles,
                                                         const Eigen::Ref<const Positions>& positions) {
  std::vector<std::vector<int>> faces;
  size_t i = 0;
  while (i < triangles.size()) {
    if (i + 1 < triangles.size()) {
      std::vector<int> quad = merge_pair(triangles[i], triangles[i + 1]);
      const double max_bend = is_fan_split(triangles[i], triangles[i + 1]) ? kMaxFanSplitBend
                                                                            : kMaxOtherPairBend;
      if (!quad.empty() && convex_and_flat(quad, positions, max_bend)) {
        faces.push_back(std::move(quad));
        i += 2;
        continue;
      }
    }
    faces.push_back({triangles[i][0], triangles[i][1], triangles[i][2]});
    ++i;
  }
  return faces;
}

std::vector<Triangle> encode_ngon_fan_corners(const Topology& topology, const std::vector<int>& faces,
                                              std::vector<int>* rotated) {
  std::vector<Triangle> triangles;
  int previous_anchor = -1;
  for (size_t k = 0; k < faces.size(); ++k) {
    const int f = faces[k];
    const int first = topology.face_start()[f], n = topology.face_size(f);
    const auto corner = [&](int i) { return first + i % n; };
    const int start = topology.face_vertices()[first] == previous_anchor ? 1 : 0;
    if (start && rotated) rotated->push_back(static_cast<int>(k));
    for (int i = 1; i + 1 < n; ++i) triangles.push_back({corner(start), corner(start + i), corner(start + i + 1)});
    previous_anchor = topology.face_vertices()[corner(start)];
  }
  return triangles;
}

std::vector<Triangle> encode_ngon_fans(const Topology& topology, std::vector<int>* rotated) {
  std::vector<int> faces(static_cast<size_t>(topology.num_faces()));
  for (size_t f = 0; f < faces.size(); ++f) faces[f] = static_cast<int>(f);
  std::vector<Triangle> triangles = encode_ngon_fan_corners(topology, faces, rotated);
  for (Triangle& t : triangles)
    for (int& c : t) c = topology.face_vertices()[c];
  return triangles;
}

}  // namespace sk
