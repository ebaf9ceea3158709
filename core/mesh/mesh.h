// The one mesh model of the core: polygon connectivity (quads, triangles, n-gons) shared by every
// shape of a character, plus positions as n×3 matrices of doubles.
//
// Topology keeps the faces exactly in the order they were given (the file's order); an OpenMesh
// half-edge structure orders the 1-rings during construction. Positions are separate so that the
// rest shape and every sculpt share one Topology.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace OpenMesh {
class PolyConnectivity;
}

namespace sk {

// n×3, row i = vertex i. Row-major so a row is three contiguous doubles (cache- and GL-friendly).
using Positions = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

class Topology {
 public:
  // Inputs: number of vertices, faces as vertex-index lists (each ≥ 3 distinct indices < n).
  // Throws sk::Error naming `source` on invalid indices. Faces that cannot be added to a manifold
  // half-edge structure (third face on an edge, wrong orientation) are kept in the face list but
  // flagged; see non_manifold_faces().
  Topology(int num_vertices, const std::vector<std::vector<int>>& faces,
           const std::string& source = "");

  int num_vertices() const { return num_vertices_; }
  int num_faces() const { return static_cast<int>(face_start_.size()) - 1; }
  int face_size(int f) const { return face_start_[f + 1] - face_start_[f]; }
  std::span<const int> face(int f) const {
    return {face_vertices_.data() + face_start_[f], static_cast<size_t>(face_size(f))};
  }
  // CSR arrays: face f owns face_vertices()[face_start()[f] .. face_start()[f+1]).
  const std::vector<int>& face_start() const { return face_start_; }
  const std::vector<int>& face_vertices() const { return face_vertices_; }

  int num_quads() const;
  int num_triangles() const;
  int num_ngons() const;  // faces with more than 4 vertices

  // Unique undirected polygon edges (v0 < v1), sorted. No triangulation diagonals.
  const std::vector<std::array<int, 2>>& edges() const { return edges_; }

  // Vertex 1-ring: neighbours in counter-clockwise order around the vertex (as seen from the
  // outside of a consistently oriented mesh). For boundary vertices the ring starts and ends at
  // the two boundary neighbours. Non-manifold vertices fall back to the unordered edge neighbours.
  std::span<const int> ring(int v) const {
    return {ring_vertices_.data() + ring_start_[v],
            static_cast<size_t>(ring_start_[v + 1] - ring_start_[v])};
  }
  const std::vector<int>& ring_start() const { return ring_start_; }
  const std::vector<int>& ring_vertices() const { return ring_vertices_; }

  bool is_boundary_vertex(int v) const { return boundary_vertex_[v] != 0; }
  // Faces incident to each vertex (CSR).
  std::span<const int> vertex_faces(int v) const {
    return {vertex_face_list_.data() + vertex_face_start_[v],
            static_cast<size_t>(vertex_face_start_[v + 1] - vertex_face_start_[v])};
  }

  // Connected components over polygon edges; isolated vertices form their own component.
  int num_components() const { return num_components_; }
  const std::vector<int>& component() const { return component_; }  // per vertex
  int num_boundary_loops() const { return num_boundary_loops_; }

  // Faces OpenMesh refused (non-manifold edge or orientation conflict) and isolated vertices.
  const std::vector<int>& non_manifold_faces() const { return non_manifold_faces_; }
  int num_isolated_vertices() const;

  // True when both have the same vertex count and identical face lists.
  bool same_connectivity(const Topology& other) const;
  // Index of the first face that differs (or -1; num_faces() of the smaller if counts differ).
  int first_differing_face(const Topology& other) const;

 private:
  void build_halfedges(OpenMesh::PolyConnectivity& he);
  void build_edges();
  void build_vertex_faces();
  void build_rings(const OpenMesh::PolyConnectivity& he);
  void build_components(const OpenMesh::PolyConnectivity& he);

  int num_vertices_ = 0;
  std::vector<int> face_start_{0};
  std::vector<int> face_vertices_;
  std::vector<std::array<int, 2>> edges_;
  std::vector<int> ring_start_, ring_vertices_;
  std::vector<int> vertex_face_start_, vertex_face_list_;
  std::vector<char> boundary_vertex_;
  std::vector<int> component_;
  int num_components_ = 0;
  int num_boundary_loops_ = 0;
  std::vector<int> non_manifold_faces_;
};

using TopologyPtr = std::shared_ptr<const Topology>;

// Throws sk::Error(source_name, …) naming both inputs, their vertex and face counts and the
// first differing face when the two connectivities differ.
void check_same_connectivity(const Topology& source, const std::string& source_name,
                             const Topology& target, const std::string& target_name);

// A shape: shared connectivity + its own positions.
struct Mesh {
  TopologyPtr topology;
  Positions positions;
};

// Connected components of the vertices over the faces with face_used[f] != 0 (empty = all faces);
// a vertex on no used face is a component of its own. Components are numbered in the order of
// their lowest vertex. Output: per vertex its component; returns the component count.
int connected_components(const Topology& topology, std::span<const char> face_used,
                         std::vector<int>& component);

// Edge vectors of face f, one column per polygon edge: column k = x[v_{k+1}] − x[v_k].
Eigen::Matrix3Xd face_edge_vectors(const Topology& topology, const Positions& x, int f);

// Area-weighted face normal vector (length = polygon area) via the vector area formula.
Eigen::Vector3d face_vector_area(const Topology& topology, const Positions& x, int f);

// Per-vertex area-weighted unit normals (zero for isolated or fully degenerate vertices).
Positions vertex_normals(const Topology& topology, const Positions& x);

// Signed volume enclosed by a closed, consistently oriented mesh (positive for outward faces),
// polygons fan-triangulated from their first vertex.
double enclosed_volume(const Topology& topology, const Positions& x);
// 6 × one polygon's contribution to enclosed_volume() (its fan triangles against the origin).
double face_six_volume(std::span<const int> face, const Positions& x);

// Length of the bounding-box diagonal of the positions (0 for empty input).
double bounding_box_diagonal(const Positions& x);

}  // namespace sk
