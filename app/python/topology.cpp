// sculptkit.Topology, the connectivity check and the procedural quad sphere.
#include <pybind11/stl.h>

#include <algorithm>

#include "app/python/arrays.h"
#include "app/python/bindings.h"
#include "core/base/error.h"
#include "core/mesh/primitives.h"

namespace sk::python {

namespace {

std::vector<std::vector<int>> faces_from_sequence(const py::handle& faces) {
  if (!py::isinstance<py::sequence>(faces) || py::isinstance<py::str>(faces))
    throw Error("faces", "expected a sequence of faces (sequences of vertex indices)");
  std::vector<std::vector<int>> out;
  for (const auto face : py::reinterpret_borrow<py::sequence>(faces))
    out.push_back(to_indices(face, "faces: face " + std::to_string(out.size())));
  return out;
}

std::vector<std::vector<int>> faces_from_csr(const std::vector<int>& face_start,
                                             const std::vector<int>& face_vertices) {
  const bool valid = !face_start.empty() && face_start.front() == 0 &&
                     face_start.back() == static_cast<int>(face_vertices.size()) &&
                     std::is_sorted(face_start.begin(), face_start.end());
  if (!valid)
    throw Error("face_start", "must rise from 0 to len(face_vertices) (" +
                                  std::to_string(face_vertices.size()) + ")");
  std::vector<std::vector<int>> out(face_start.size() - 1);
  for (size_t f = 0; f + 1 < face_start.size(); ++f)
    out[f].assign(face_vertices.begin() + face_start[f], face_vertices.begin() + face_start[f + 1]);
  return out;
}

int vertex_count(const std::vector<std::vector<int>>& faces, const py::object& num_vertices) {
  if (!num_vertices.is_none()) return num_vertices.cast<int>();
  int highest = -1;
  for (const auto& face : faces)
    for (int v : face) highest = std::max(highest, v);
  return highest + 1;
}

TopologyHandle make_topology(const std::vector<std::vector<int>>& faces, const py::object& num_vertices) {
  const int n = vertex_count(faces, num_vertices);
  py::gil_scoped_release unlocked;
  return {std::make_shared<const Topology>(n, faces, "faces")};
}

}  // namespace

py::list face_list(const Topology& topology) {
  py::list out;
  for (int f = 0; f < topology.num_faces(); ++f) {
    const auto face = topology.face(f);
    out.append(py::cast(std::vector<int>(face.begin(), face.end())));
  }
  return out;
}

void bind_topology(py::module_& m) {
  py::class_<TopologyHandle>(m, "Topology",
                             "Polygon connectivity (quads, triangles, n-gons) shared by every shape "
                             "of a character.\nFaces keep their order; vertex indices are 0-based.")
      .def(py::init([](const py::handle& faces, const py::object& num_vertices) {
             return make_topology(faces_from_sequence(faces), num_vertices);
           }),
           py::arg("faces"), py::arg("num_vertices") = py::none(),
           "Topology(faces, num_vertices=None)\n\nfaces: sequence of faces, each a sequence of >= 3 "
           "distinct vertex indices.\nnum_vertices: vertex count (default: highest index + 1).")
      .def_static(
          "from_csr",
          [](const py::handle& face_start, const py::handle& face_vertices, const py::object& num_vertices) {
            return make_topology(faces_from_csr(to_indices(face_start, "face_start"),
                                                to_indices(face_vertices, "face_vertices")),
                                 num_vertices);
          },
          py::arg("face_start"), py::arg("face_vertices"), py::arg("num_vertices") = py::none(),
          "Topology from CSR arrays: face f is face_vertices[face_start[f]:face_start[f+1]]\n"
          "(Blender: face_start = loop_start with the loop count appended).")
      .def_property_readonly("num_vertices", &TopologyHandle::num_vertices)
      .def_property_readonly("num_faces", [](const TopologyHandle& t) { return t.topology->num_faces(); })
      .def_property_readonly("num_components", [](const TopologyHandle& t) { return t.topology->num_components(); })
      .def_property_readonly("faces", [](const TopologyHandle& t) { return face_list(*t.topology); },
                             "Faces as a list of lists of vertex indices (a copy).")
      .def_property_readonly("face_start", [](const TopologyHandle& t) { return copy_to_numpy(t.topology->face_start()); },
                             "CSR offsets, int32 (num_faces + 1,) (a copy).")
      .def_property_readonly("face_vertices", [](const TopologyHandle& t) { return copy_to_numpy(t.topology->face_vertices()); },
                             "CSR vertex indices, int32 (a copy).")
      .def("same_connectivity",
           [](const TopologyHandle& a, const TopologyHandle& b) { return a.topology->same_connectivity(*b.topology); },
           py::arg("other"), "True when both have the same vertex count and identical face lists.")
      .def("__repr__", [](const TopologyHandle& t) {
        return "<sculptkit.Topology " + std::to_string(t.topology->num_vertices()) + " vertices, " +
               std::to_string(t.topology->num_faces()) + " faces>";
      });

  m.def(
      "check_same_connectivity",
      [](const TopologyHandle& source, const TopologyHandle& target, const std::string& source_name,
         const std::string& target_name) {
        check_same_connectivity(*source.topology, source_name, *target.topology, target_name);
      },
      py::arg("source"), py::arg("target"), py::arg("source_name") = "source",
      py::arg("target_name") = "target",
      "Raises sculptkit.Error (the CLI's message: counts and the first differing face) unless the "
      "two topologies are identical.");

  m.def(
      "quad_sphere",
      [](int n, double radius) {
        if (n < 1) throw Error("quad_sphere", "n must be >= 1");
        Mesh mesh = make_quad_sphere(n, radius);
        return py::make_tuple(TopologyHandle{mesh.topology}, to_numpy(std::move(mesh.positions)));
      },
      py::arg("n"), py::arg("radius") = 1.0,
      "(Topology, positions) of a closed quad sphere with 6n^2 faces and 6n^2+2 vertices "
      "(the benchmarks' test mesh).");
}

}  // namespace sk::python
