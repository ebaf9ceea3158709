// The Python-side objects of the sculptkit module and the functions that register them.
#pragma once
#include <pybind11/pybind11.h>

#include <span>
#include <string>

#include "core/base/settings.h"
#include "core/mesh/document.h"
#include "core/mesh/mesh.h"

namespace sk::python {

namespace py = pybind11;

// sculptkit.Topology: shared, immutable connectivity (every shape of a character uses one).
struct TopologyHandle {
  TopologyPtr topology;
  int num_vertices() const { return topology->num_vertices(); }
};

// sculptkit.Document: one loaded character (app/python/document.cpp; pose methods in pose.cpp).
struct DocumentHandle {
  Document doc;
};

// Faces as a list of lists of vertex indices.
py::list face_list(const Topology& topology);

// A setting's default as a Python value; its keyword argument with that default; and
// ", name=default, ..." for a docstring's signature line (app/python/settings.cpp).
py::object setting_default(const Setting& setting);
py::arg_v setting_arg(const Setting& setting);
std::string keyword_list(std::span<const Setting> settings);

void bind_settings(py::module_& m);
void bind_topology(py::module_& m);
void bind_document(py::module_& m);
void bind_transfer(py::module_& m);
void bind_bandage(py::module_& m);
void bind_relax(py::module_& m);
void bind_report(py::module_& m);
// Adds the pose methods to sculptkit.Document (after bind_document).
void bind_pose(py::module_& m);

}  // namespace sk::python
