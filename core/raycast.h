// Ray casting against the current shape of a mesh, accelerated by a bounding-volume hierarchy over
// the polygons, so a brush dab on a 400k-vertex mesh picks in well under a millisecond.
#pragma once
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "mesh.h"

namespace sk {

struct RayHit {
  int face = -1;          // polygon hit
  int vertex = -1;        // vertex of that polygon nearest to the hit point
  Eigen::Vector3d point;  // hit point
  double distance = 0;    // along the (normalised) ray direction
};

class RayCaster {
 public:
  // Inputs: topology and positions. Builds the hierarchy (O(n log n)).
  RayCaster(TopologyPtr topology, const Positions& positions);

  // Positions changed but connectivity did not (a solve moved vertices): refit the boxes in O(n)
  // without rebuilding the tree.
  void refit(const Positions& positions);

  // Nearest hit along origin + t·direction, t ≥ 0; both faces of a polygon count.
  std::optional<RayHit> cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;

 private:
  struct Node;
  TopologyPtr topology_;
  Positions positions_;
  std::vector<Node> nodes_;
  std::vector<int> face_order_;
};

}  // namespace sk
