// Ray casting against the current shape of a mesh, accelerated by a bounding-volume hierarchy over
// the polygons, so a brush dab on a 400k-vertex mesh picks in well under a millisecond.
//
// Polygons are intersected as a triangle fan from their first vertex (the same split the renderer
// draws), but hits report the polygon. The tree is built once per connectivity (binned SAH,
// O(n log n)); when a solve moves vertices, refit() updates the boxes in O(n) without rebuilding.
// cast() is const and keeps no scratch state, so several threads may cast at once.
#pragma once
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/mesh/mesh.h"

namespace sk {

struct RayHit {
  int face = -1;          // polygon hit
  int vertex = -1;        // vertex of that polygon nearest to the hit point
  Eigen::Vector3d point;  // hit point
  double distance = 0;    // along the (normalised) ray direction
};

class RayCaster {
 public:
  // Inputs: topology and positions (rows = topology->num_vertices(), else sk::Error). Builds the
  // hierarchy (O(n log n)).
  RayCaster(TopologyPtr topology, const Positions& positions);

  // Positions changed but connectivity did not (a solve moved vertices): refit the boxes in O(n)
  // without rebuilding the tree. Throws sk::Error when the row count differs.
  void refit(const Positions& positions);

  // Nearest hit along origin + t·direction, t ≥ 0; both faces of a polygon count. The direction
  // need not be unit length (distance is measured along its normalisation); a zero or non-finite
  // ray hits nothing.
  std::optional<RayHit> cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;

  const Positions& positions() const { return positions_; }
  const TopologyPtr& topology() const { return topology_; }
  int num_nodes() const { return static_cast<int>(nodes_.size()); }

 private:
  struct Node {
    double lo[3], hi[3];
    int first = 0;  // leaf: first slot in face_order_; inner: index of the left child (right = +1)
    int count = 0;  // leaf: number of faces (> 0); inner: 0
  };
  void build();
  void fit_leaf(Node& node) const;
  // Nearest fan-triangle hit of polygon f closer than `best` (updated); true when one was found.
  bool intersect_face(int f, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                      double& best) const;

  TopologyPtr topology_;
  Positions positions_;
  std::vector<Node> nodes_;
  std::vector<int> face_order_;
};

}  // namespace sk
