#include "test_meshes.h"

#include "primitives.h"

namespace sk::test {

Mesh make_planar_mixed_patch() {
  const Mesh grid = make_quad_grid(4, 3);
  const int row = 5;
  std::vector<std::vector<int>> faces;
  for (int f = 0; f < grid.topology->num_faces(); ++f) {
    auto v = grid.topology->face(f);
    if (f == 0) {
      faces.push_back({v[0], v[1], v[2]});
      faces.push_back({v[0], v[2], v[3]});
    } else if (f == 6) {
      const int a = v[0];
      faces.push_back({a, a + 1, a + 2, a + 2 + row, a + 1 + row, a + row});
    } else if (f != 7) {
      faces.push_back({v.begin(), v.end()});
    }
  }
  return {std::make_shared<Topology>(grid.topology->num_vertices(), faces), grid.positions};
}

}  // namespace sk::test
