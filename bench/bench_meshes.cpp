#include "bench_meshes.h"

#include <cmath>
#include <map>

#include "primitives.h"

namespace sk::bench {

const Mesh& quad_sphere_with_vertices(int vertices) {
  static std::map<int, Mesh> cache;
  auto it = cache.find(vertices);
  if (it == cache.end()) {
    const int n = static_cast<int>(std::lround(std::sqrt((vertices - 2) / 6.0)));
    it = cache.emplace(vertices, make_quad_sphere(n)).first;
  }
  return it->second;
}

}  // namespace sk::bench
