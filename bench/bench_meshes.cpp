#include "bench/bench_meshes.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>

#include "core/mesh/primitives.h"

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

std::vector<int> breadth_first_order(const Topology& topology, int seed) {
  std::vector<char> seen(static_cast<size_t>(topology.num_vertices()), 0);
  std::vector<int> order{seed};
  seen[static_cast<size_t>(seed)] = 1;
  for (size_t next = 0; next < order.size(); ++next)
    for (int w : topology.ring(order[next]))
      if (!seen[static_cast<size_t>(w)]) {
        seen[static_cast<size_t>(w)] = 1;
        order.push_back(w);
      }
  return order;
}

std::string shared_data_dir() {
  const char* data = std::getenv("SK_SHARED_DATA_DIR");
  return data ? data : SK_SHARED_DATA_DIR;
}

double status_mb(const std::string& key) {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind(key + ":", 0) == 0) return std::stod(line.substr(key.size() + 1)) / 1024.0;
  return 0;
}

void reset_peak_rss() { std::ofstream("/proc/self/clear_refs") << "5"; }

}  // namespace sk::bench
