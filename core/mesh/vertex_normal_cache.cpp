#include "core/mesh/vertex_normal_cache.h"

namespace sk {

const Positions& VertexNormalCache::update(const Topology& topology, const Positions& x) {
  if (&topology != topology_ || shape_.rows() != x.rows()) {
    topology_ = &topology;
    shape_ = x;
    normals_ = vertex_normals(topology, x);
    mark_.assign(static_cast<size_t>(x.rows()), 0);
    return normals_;
  }
  changed_.clear();
  for (Eigen::Index v = 0; v < x.rows(); ++v)
    if (x.row(v) != shape_.row(v)) changed_.push_back(static_cast<int>(v));
  if (4 * changed_.size() > static_cast<size_t>(x.rows())) {
    shape_ = x;
    normals_ = vertex_normals(topology, x);
  } else if (!changed_.empty()) {
    for (int v : changed_) shape_.row(v) = x.row(v);
    recompute_around(topology, x);
  }
  return normals_;
}

// Every vertex of a face touching a changed vertex: its faces in ascending order, as in
// vertex_normals(), so the floating-point sum is the same.
void VertexNormalCache::recompute_around(const Topology& topology, const Positions& x) {
  ++call_;
  for (int c : changed_)
    for (int f : topology.vertex_faces(c))
      for (int v : topology.face(f)) {
        if (mark_[static_cast<size_t>(v)] == call_) continue;
        mark_[static_cast<size_t>(v)] = call_;
        Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
        for (int g : topology.vertex_faces(v)) sum += face_vector_area(topology, x, g).transpose();
        const double length = sum.norm();
        normals_.row(v) = length > 0 ? Eigen::RowVector3d(sum / length) : sum;
      }
}

}  // namespace sk
