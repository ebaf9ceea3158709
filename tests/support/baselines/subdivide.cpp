#include "tests/support/baselines/subdivide.h"

#include <algorithm>

#include "core/base/error.h"

namespace sk {

Subdivision subdivide_polygons(const Topology& topology) {
  const int nv = topology.num_vertices();
  const auto& edges = topology.edges();
  const int ne = static_cast<int>(edges.size());
  auto edge_vertex = [&](int a, int b) {
    const std::array<int, 2> key{std::min(a, b), std::max(a, b)};
    auto it = std::lower_bound(edges.begin(), edges.end(), key);
    return nv + static_cast<int>(it - edges.begin());
  };
  std::vector<Eigen::Triplet<double>> entries;
  for (int v = 0; v < nv; ++v) entries.emplace_back(v, v, 1.0);
  for (int e = 0; e < ne; ++e)
    for (int end : edges[e]) entries.emplace_back(nv + e, end, 0.5);
  std::vector<std::vector<int>> faces;
  faces.reserve(topology.face_vertices().size());
  for (int f = 0; f < topology.num_faces(); ++f) {
    auto fv = topology.face(f);
    const int n = static_cast<int>(fv.size());
    const int centre = nv + ne + f;
    for (int v : fv) entries.emplace_back(centre, v, 1.0 / n);
    for (int k = 0; k < n; ++k) {
      const int previous = fv[(k + n - 1) % n], next = fv[(k + 1) % n];
      faces.push_back({fv[k], edge_vertex(fv[k], next), centre, edge_vertex(previous, fv[k])});
    }
  }
  Subdivision result;
  const int total = nv + ne + topology.num_faces();
  result.weights.resize(total, nv);
  result.weights.setFromTriplets(entries.begin(), entries.end());
  result.topology = std::make_shared<Topology>(total, faces, "subdivision");
  return result;
}

Positions subdivide_positions(const Subdivision& subdivision, const Positions& positions) {
  if (positions.rows() != subdivision.weights.cols())
    throw Error("subdivision", "positions have " + std::to_string(positions.rows()) +
                                   " vertices, expected " +
                                   std::to_string(subdivision.weights.cols()));
  return Positions(subdivision.weights * positions);
}

}  // namespace sk
