// Vertex normals of a shape that changes a few vertices at a time (a live preview while painting):
// only the vertices sharing a face with a changed vertex are recomputed, in the same summation
// order as vertex_normals(), so the result is bit for bit what a full recomputation gives.
#pragma once
#include <vector>

#include "core/mesh/mesh.h"

namespace sk {

class VertexNormalCache {
 public:
  // Inputs: topology and shape x (n×3, n = topology.num_vertices()). Output: the normals of x
  // (n×3), valid until the next call. The first call, another topology object or a change of
  // more than a quarter of the rows recomputes everything.
  const Positions& update(const Topology& topology, const Positions& x);

 private:
  // The normals of every vertex sharing a face with a vertex in changed_.
  void recompute_around(const Topology& topology, const Positions& x);
  const Topology* topology_ = nullptr;  // the topology and shape the normals belong to
  Positions shape_;
  Positions normals_;
  std::vector<int> changed_;  // scratch, reused per call (a preview arrives every dab)
  std::vector<int> mark_;     // scratch: vertices already recomputed in this call
  int call_ = 0;
};

}  // namespace sk
