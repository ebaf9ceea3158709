#include "core/mesh/primitives.h"

#include <map>
#include <tuple>

namespace sk {

Mesh make_quad_grid(int nx, int ny, double spacing) {
  const int row = nx + 1;
  Positions x((nx + 1) * (ny + 1), 3);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) x.row(j * row + i) << i * spacing, j * spacing, 0.0;
  std::vector<std::vector<int>> faces;
  faces.reserve(static_cast<size_t>(nx) * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      int a = j * row + i;
      faces.push_back({a, a + 1, a + row + 1, a + row});
    }
  return {std::make_shared<Topology>(static_cast<int>(x.rows()), faces), x};
}

Mesh make_quad_sphere(int n, double radius) {
  // Vertices are shared along cube edges by keying on integer lattice coordinates in [-n, n]³.
  std::map<std::tuple<int, int, int>, int> index_of;
  std::vector<Eigen::Vector3d> points;
  auto vertex = [&](int a, int b, int c) {
    auto key = std::make_tuple(a, b, c);
    auto it = index_of.find(key);
    if (it != index_of.end()) return it->second;
    Eigen::Vector3d p(a, b, c);
    points.push_back(radius * p.normalized());
    return index_of[key] = static_cast<int>(points.size()) - 1;
  };
  std::vector<std::vector<int>> faces;
  // Each cube face: a fixed axis at ±n, two running axes (u, v) ordered so u × v points outward.
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1}) {
      int u_axis = (axis + 1) % 3, v_axis = (axis + 2) % 3;
      if (sign < 0) std::swap(u_axis, v_axis);
      auto at = [&](int u, int v) {
        int c[3];
        c[axis] = sign * n;
        c[u_axis] = 2 * u - n;
        c[v_axis] = 2 * v - n;
        return vertex(c[0], c[1], c[2]);
      };
      // Running axes step by 2 from −n to n, so cube edges meet the neighbouring face's fixed ±n.
      for (int v = 0; v < n; ++v)
        for (int u = 0; u < n; ++u) faces.push_back({at(u, v), at(u + 1, v), at(u + 1, v + 1), at(u, v + 1)});
    }
  Positions x(static_cast<int>(points.size()), 3);
  for (size_t i = 0; i < points.size(); ++i) x.row(static_cast<int>(i)) = points[i].transpose();
  return {std::make_shared<Topology>(static_cast<int>(x.rows()), faces), x};
}

}  // namespace sk
