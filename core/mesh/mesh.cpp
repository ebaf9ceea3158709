#include "core/mesh/mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <numeric>
#include <sstream>
#include <utility>

#include <OpenMesh/Core/Mesh/PolyConnectivity.hh>

#include "core/base/error.h"

namespace sk {

Topology::Topology(int num_vertices, const std::vector<std::vector<int>>& faces,
                   const std::string& source)
    : num_vertices_(num_vertices) {
  if (num_vertices < 0) throw Error(source, "negative vertex count");
  face_start_.reserve(faces.size() + 1);
  for (size_t f = 0; f < faces.size(); ++f) {
    const auto& face = faces[f];
    if (face.size() < 3)
      throw Error(source, "face " + std::to_string(f) + " has fewer than 3 vertices");
    for (int v : face) {
      if (v < 0 || v >= num_vertices)
        throw Error(source, "face " + std::to_string(f) + " uses vertex " + std::to_string(v) +
                                " but the mesh has " + std::to_string(num_vertices) + " vertices");
    }
    face_vertices_.insert(face_vertices_.end(), face.begin(), face.end());
    face_start_.push_back(static_cast<int>(face_vertices_.size()));
  }
  OpenMesh::PolyConnectivity he;
  build_halfedges(he);
  build_edges();
  build_vertex_faces();
  build_rings(he);
  build_components(he);
}

void Topology::build_halfedges(OpenMesh::PolyConnectivity& he) {
  for (int v = 0; v < num_vertices_; ++v) he.new_vertex();
  std::vector<OpenMesh::VertexHandle> handles;
  for (int f = 0; f < num_faces(); ++f) {
    handles.clear();
    for (int v : face(f)) handles.emplace_back(v);
    // OpenMesh reports (to std::cerr) and refuses faces that would make an edge non-manifold.
    // Check first so a studio file with a few bad faces loads quietly with a warning.
    bool repeated = false;
    for (size_t i = 0; i < handles.size() && !repeated; ++i)
      for (size_t j = i + 1; j < handles.size(); ++j)
        if (handles[i] == handles[j]) repeated = true;
    bool ok = !repeated;
    for (size_t i = 0; ok && i < handles.size(); ++i) {
      auto a = handles[i], b = handles[(i + 1) % handles.size()];
      auto h = he.find_halfedge(a, b);
      if (h.is_valid() && !he.is_boundary(h)) ok = false;
      if (!he.is_boundary(a) && he.valence(a) > 0) ok = false;  // vertex already closed
    }
    if (!ok || !he.add_face(handles).is_valid()) non_manifold_faces_.push_back(f);
  }
}

void Topology::build_edges() {
  edges_.clear();
  edges_.reserve(face_vertices_.size());
  for (int f = 0; f < num_faces(); ++f) {
    auto fv = face(f);
    for (size_t k = 0; k < fv.size(); ++k) {
      int a = fv[k], b = fv[(k + 1) % fv.size()];
      if (a != b) edges_.push_back({std::min(a, b), std::max(a, b)});
    }
  }
  std::sort(edges_.begin(), edges_.end());
  edges_.erase(std::unique(edges_.begin(), edges_.end()), edges_.end());
}

void Topology::build_vertex_faces() {
  vertex_face_start_.assign(num_vertices_ + 1, 0);
  for (int v : face_vertices_) ++vertex_face_start_[v + 1];
  std::partial_sum(vertex_face_start_.begin(), vertex_face_start_.end(),
                   vertex_face_start_.begin());
  vertex_face_list_.resize(face_vertices_.size());
  std::vector<int> fill(vertex_face_start_.begin(), vertex_face_start_.end() - 1);
  for (int f = 0; f < num_faces(); ++f)
    for (int v : face(f)) vertex_face_list_[fill[v]++] = f;
}

void Topology::build_rings(const OpenMesh::PolyConnectivity& he) {
  ring_start_.assign(num_vertices_ + 1, 0);
  ring_vertices_.clear();
  boundary_vertex_.assign(num_vertices_, 0);
  std::vector<char> in_manifold(num_faces(), 1);
  for (int f : non_manifold_faces_) in_manifold[f] = 0;

  // Edge neighbours from the sorted edge list: the fallback for vertices OpenMesh cannot order.
  std::vector<std::vector<int>> edge_neighbours(num_vertices_);
  for (const auto& e : edges_) {
    edge_neighbours[e[0]].push_back(e[1]);
    edge_neighbours[e[1]].push_back(e[0]);
  }
  std::vector<int> ring;
  for (int v = 0; v < num_vertices_; ++v) {
    ring.clear();
    OpenMesh::VertexHandle vh(v);
    bool touches_bad_face = false;
    for (int f : vertex_faces(v)) touches_bad_face |= !in_manifold[f];
    if (!touches_bad_face && he.valence(vh) > 0) {
      // Start at the boundary outgoing halfedge so the ring runs from one boundary neighbour to
      // the other; OpenMesh keeps that halfedge as the vertex's outgoing halfedge.
      auto start = he.halfedge_handle(vh);
      auto h = start;
      do {
        ring.push_back(he.to_vertex_handle(h).idx());
        h = he.next_halfedge_handle(he.opposite_halfedge_handle(h));
      } while (h != start && ring.size() <= edge_neighbours[v].size());
      // opposite→next turns clockwise around v; reverse for counter-clockwise. Starting at the
      // boundary halfedge, the reversed ring runs from one boundary neighbour to the other.
      std::reverse(ring.begin(), ring.end());
    }
    if (ring.size() != edge_neighbours[v].size()) ring = edge_neighbours[v];
    boundary_vertex_[v] = he.is_boundary(vh) || touches_bad_face;
    ring_vertices_.insert(ring_vertices_.end(), ring.begin(), ring.end());
    ring_start_[v + 1] = static_cast<int>(ring_vertices_.size());
  }
}

void Topology::build_components(const OpenMesh::PolyConnectivity& he) {
  num_components_ = connected_components(*this, {}, component_);
  // Boundary loops: walk boundary halfedges of the manifold part once each.
  num_boundary_loops_ = 0;
  std::vector<char> seen(he.n_halfedges(), 0);
  for (auto h : he.halfedges()) {
    if (!he.is_boundary(h) || seen[h.idx()]) continue;
    ++num_boundary_loops_;
    auto g = h;
    do {
      seen[g.idx()] = 1;
      g = he.next_halfedge_handle(g);
    } while (g != h && !seen[g.idx()]);
  }
}

int connected_components(const Topology& topology, std::span<const char> face_used,
                         std::vector<int>& component) {
  const int n = topology.num_vertices();
  component.assign(n, -1);
  int count = 0;
  std::vector<int> stack;
  for (int seed = 0; seed < n; ++seed) {
    if (component[seed] >= 0) continue;
    component[seed] = count;
    stack.push_back(seed);
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int f : topology.vertex_faces(v)) {
        if (!face_used.empty() && !face_used[f]) continue;
        for (int w : topology.face(f))
          if (component[w] < 0) {
            component[w] = count;
            stack.push_back(w);
          }
      }
    }
    ++count;
  }
  return count;
}

int Topology::num_quads() const {
  int n = 0;
  for (int f = 0; f < num_faces(); ++f) n += face_size(f) == 4;
  return n;
}
int Topology::num_triangles() const {
  int n = 0;
  for (int f = 0; f < num_faces(); ++f) n += face_size(f) == 3;
  return n;
}
int Topology::num_ngons() const { return num_faces() - num_quads() - num_triangles(); }

int Topology::num_isolated_vertices() const {
  int n = 0;
  for (int v = 0; v < num_vertices_; ++v) n += vertex_face_start_[v] == vertex_face_start_[v + 1];
  return n;
}

bool Topology::same_connectivity(const Topology& other) const {
  return num_vertices_ == other.num_vertices_ && face_start_ == other.face_start_ &&
         face_vertices_ == other.face_vertices_;
}

int Topology::first_differing_face(const Topology& other) const {
  int common = std::min(num_faces(), other.num_faces());
  for (int f = 0; f < common; ++f) {
    auto a = face(f), b = other.face(f);
    if (!std::equal(a.begin(), a.end(), b.begin(), b.end())) return f;
  }
  return num_faces() == other.num_faces() ? -1 : common;
}

void check_same_connectivity(const Topology& source, const std::string& source_name,
                             const Topology& target, const std::string& target_name) {
  if (source.same_connectivity(target)) return;
  std::ostringstream problem;
  problem << "connectivity differs from " << target_name << ": " << source.num_vertices()
          << " vertices / " << source.num_faces() << " faces vs " << target.num_vertices()
          << " vertices / " << target.num_faces() << " faces";
  const int f = source.first_differing_face(target);
  auto list = [](const Topology& t, int face) {
    if (face < 0 || face >= t.num_faces()) return std::string("(none)");
    std::ostringstream s;
    const char* separator = "[";
    for (int v : t.face(face)) s << std::exchange(separator, " ") << v;
    s << "]";
    return s.str();
  };
  if (f >= 0)
    problem << "; first differing face " << f << ": " << list(source, f) << " vs "
            << list(target, f);
  throw Error(source_name, problem.str());
}

Eigen::Matrix3Xd face_edge_vectors(const Topology& topology, const Positions& x, int f) {
  auto fv = topology.face(f);
  const int n = static_cast<int>(fv.size());
  Eigen::Matrix3Xd d(3, n);
  for (int k = 0; k < n; ++k) d.col(k) = (x.row(fv[(k + 1) % n]) - x.row(fv[k])).transpose();
  return d;
}

Eigen::Vector3d face_vector_area(const Topology& topology, const Positions& x, int f) {
  auto fv = topology.face(f);
  const size_t n = fv.size();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const Eigen::Vector3d origin = x.row(fv[0]).transpose();
  for (size_t k = 1; k + 1 < n; ++k) {
    Eigen::Vector3d a = x.row(fv[k]).transpose() - origin;
    Eigen::Vector3d b = x.row(fv[k + 1]).transpose() - origin;
    sum += a.cross(b);
  }
  return 0.5 * sum;
}

Positions vertex_normals(const Topology& topology, const Positions& x) {
  Positions normals = Positions::Zero(topology.num_vertices(), 3);
  for (int f = 0; f < topology.num_faces(); ++f) {
    Eigen::RowVector3d area = face_vector_area(topology, x, f).transpose();
    for (int v : topology.face(f)) normals.row(v) += area;
  }
  for (int v = 0; v < normals.rows(); ++v) {
    double len = normals.row(v).norm();
    if (len > 0) normals.row(v) /= len;
  }
  return normals;
}

double face_six_volume(std::span<const int> face, const Positions& x) {
  const Eigen::RowVector3d a = x.row(face[0]);
  double six = 0;
  for (size_t k = 1; k + 1 < face.size(); ++k)
    six += a.dot(Eigen::RowVector3d(x.row(face[k])).cross(Eigen::RowVector3d(x.row(face[k + 1]))));
  return six;
}

double enclosed_volume(const Topology& topology, const Positions& x) {
  double six_volume = 0;
  for (int f = 0; f < topology.num_faces(); ++f) six_volume += face_six_volume(topology.face(f), x);
  return six_volume / 6.0;
}

double bounding_box_diagonal(const Positions& x) {
  if (x.rows() == 0) return 0.0;
  return (x.colwise().maxCoeff() - x.colwise().minCoeff()).norm();
}

}  // namespace sk
