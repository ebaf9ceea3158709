// sculptkit.load and sculptkit.Document: a character's rest mesh and its ordered, named sculpts,
// read and written by core/io (atomic writes, never over the input file).
#include <pybind11/stl.h>

#include "app/python/arrays.h"
#include "app/python/bindings.h"
#include "core/base/error.h"
#include "core/io/io.h"

namespace sk::python {

namespace {

const char* format_name(FileFormat format) {
  switch (format) {
    case FileFormat::obj: return "obj";
    case FileFormat::gltf: return "gltf";
    case FileFormat::glb: return "glb";
  }
  return "?";
}

DocumentHandle load(const std::string& path) {
  py::gil_scoped_release unlocked;
  return {load_document(path)};
}

py::dict sculpt_dict(const Document& doc) {
  py::dict out;  // insertion-ordered: the file's order
  for (const auto& s : doc.sculpts) out[py::str(s.name)] = copy_to_numpy(s.positions);
  return out;
}

Sculpt to_sculpt(const Document& doc, const std::string& name, const py::handle& shape) {
  if (name.empty()) throw Error("sculpts", "a sculpt needs a non-empty name");
  return {name, to_positions(shape, doc.rest.rows(), "sculpt '" + name + "'")};
}

// Replaces every sculpt; the document is unchanged when any entry is invalid.
void set_sculpts(Document& doc, const py::dict& sculpts) {
  std::vector<Sculpt> converted;
  for (const auto& [name, shape] : sculpts) {
    if (!py::isinstance<py::str>(name)) throw Error("sculpts", "names must be strings");
    converted.push_back(to_sculpt(doc, name.cast<std::string>(), shape));
  }
  doc.sculpts = std::move(converted);
}

void set_sculpt(Document& doc, const std::string& name, const py::handle& shape) {
  Sculpt sculpt = to_sculpt(doc, name, shape);
  const int index = doc.find_sculpt(name);
  if (index >= 0) doc.sculpts[static_cast<size_t>(index)] = std::move(sculpt);
  else doc.sculpts.push_back(std::move(sculpt));
}

void remove_sculpt(Document& doc, const std::string& name) {
  const int index = doc.find_sculpt(name);
  if (index < 0) throw Error(doc.path, "has no sculpt named '" + name + "'");
  doc.sculpts.erase(doc.sculpts.begin() + index);
}

std::vector<std::string> save(const Document& doc, const std::string& path, bool normal_deltas, bool sparse) {
  SaveOptions options;
  options.normal_deltas = normal_deltas;
  options.sparse = sparse;
  py::gil_scoped_release unlocked;
  return save_document(doc, path, options);
}

}  // namespace

void bind_document(py::module_& m) {
  py::class_<DocumentHandle>(m, "Document",
                             "One character: rest mesh, ordered named sculpts (full positions, not "
                             "deltas) and what is needed to write the file back the way it came in.")
      .def_property_readonly("path", [](const DocumentHandle& d) { return d.doc.path; },
                             "The file it was loaded from.")
      .def_property_readonly("format", [](const DocumentHandle& d) { return format_name(d.doc.format); },
                             "'obj', 'gltf' or 'glb'.")
      .def_property_readonly("num_vertices", [](const DocumentHandle& d) { return d.doc.num_vertices(); })
      .def_property_readonly("topology", [](const DocumentHandle& d) { return TopologyHandle{d.doc.topology}; },
                             "The shared sculptkit.Topology.")
      .def_property_readonly("faces", [](const DocumentHandle& d) { return face_list(*d.doc.topology); },
                             "Faces as a list of lists of vertex indices (a copy), in the file's order.")
      .def_property(
          "rest", [](const DocumentHandle& d) { return copy_to_numpy(d.doc.rest); },
          [](DocumentHandle& d, const py::handle& rest) { d.doc.rest = to_positions(rest, d.doc.rest.rows(), "rest"); },
          "Rest positions, float64 (n, 3). Reading returns a copy; assigning validates.")
      .def_property("sculpts", [](const DocumentHandle& d) { return sculpt_dict(d.doc); },
                    [](DocumentHandle& d, const py::dict& s) { set_sculpts(d.doc, s); },
                    "Ordered dict name -> float64 (n, 3) full positions (a copy). Assigning a dict "
                    "replaces every sculpt.")
      .def_property_readonly("sculpt_names", [](const DocumentHandle& d) {
        std::vector<std::string> names;
        for (const auto& s : d.doc.sculpts) names.push_back(s.name);
        return names;
      })
      .def_property_readonly("warnings", [](const DocumentHandle& d) { return d.doc.warnings; },
                             "Non-fatal problems found while loading.")
      .def("sculpt", [](const DocumentHandle& d, const std::string& name) {
             const int index = d.doc.find_sculpt(name);
             if (index < 0) throw Error(d.doc.path, "has no sculpt named '" + name + "'");
             return copy_to_numpy(d.doc.sculpts[static_cast<size_t>(index)].positions);
           }, py::arg("name"), "The named sculpt's positions (a copy).")
      .def("set_sculpt", [](DocumentHandle& d, const std::string& name, const py::handle& shape) { set_sculpt(d.doc, name, shape); },
           py::arg("name"), py::arg("positions"),
           "Replaces the sculpt of that name, or appends it.")
      .def("remove_sculpt", [](DocumentHandle& d, const std::string& name) { remove_sculpt(d.doc, name); },
           py::arg("name"))
      .def("save", [](const DocumentHandle& d, const std::string& path, bool normal_deltas, bool sparse) {
             return save(d.doc, path, normal_deltas, sparse);
           },
           py::arg("path"), py::arg("normal_deltas") = false, py::arg("sparse") = false,
           "Writes the document; the format follows the extension (.obj: the rest shape in the "
           "input's layout; .gltf/.glb: rest + sculpts as morph targets). Atomic (temporary file + "
           "rename), and refuses to overwrite the file it was loaded from, like sculptkit-cli. Returns "
           "the write's warnings (a glTF mesh shared by instances edited differently: the first "
           "instance's edit is written), one line each naming the file.")
      .def("__repr__", [](const DocumentHandle& d) {
        return "<sculptkit.Document '" + d.doc.path + "': " + std::to_string(d.doc.num_vertices()) +
               " vertices, " + std::to_string(d.doc.sculpts.size()) + " sculpts>";
      });

  m.def("load", &load, py::arg("path"),
        "Loads a .obj, .gltf or .glb file (glTF vertices welded, quads recovered, morph targets "
        "as named full-position sculpts). Raises sculptkit.Error naming the file.");
}

}  // namespace sk::python
