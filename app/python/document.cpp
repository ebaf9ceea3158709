// sculptkit.load and sculptkit.Document: a character's rest mesh and its ordered, named sculpts,
// read and written by core/io (atomic writes, never over the input file).
#include <pybind11/stl.h>

#include "app/common/transfer_report.h"
#include "app/python/arrays.h"
#include "app/python/bindings.h"
#include "core/base/error.h"
#include "core/io/document_parts.h"
#include "core/io/io.h"
#include "core/mesh/selection.h"

namespace sk::python {

namespace {

const char* format_name(FileFormat format) {
  switch (format) {
    case FileFormat::obj: return "obj";
    case FileFormat::gltf: return "gltf";
    case FileFormat::glb: return "glb";
    case FileFormat::usd: return "usd";
  }
  return "?";
}

DocumentHandle load(const std::string& path) {
  py::gil_scoped_release unlocked;
  return {load_document(path)};
}

DocumentHandle load_set(const std::string& rest_path, const std::vector<std::string>& sculpt_paths) {
  py::gil_scoped_release unlocked;
  return {load_sculpt_set(rest_path, sculpt_paths)};
}

py::dict sculpt_dict(const Document& doc) {
  py::dict out;  // insertion-ordered: the file's order
  for (size_t s = 0; s < doc.sculpts.size(); ++s)
    out[py::str(doc.sculpts[s].name)] = to_numpy(doc.sculpt_positions(static_cast<int>(s)));
  return out;
}

Sculpt to_sculpt(const Document& doc, const std::string& name, const py::handle& shape) {
  if (name.empty()) throw Error("sculpts", "a sculpt needs a non-empty name");
  return {name, SculptShape(doc.rest, to_positions(shape, doc.rest.rows(), "sculpt '" + name + "'"))};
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

void write_obj_shape(const Document& doc, const py::handle& shape, const std::string& path) {
  const Positions positions = to_positions(shape, doc.rest.rows(), "positions");
  py::gil_scoped_release unlocked;
  sk::write_obj_shape(doc, positions, path);
}

py::dict report_row(const Document& doc, const py::handle& shape) {
  const cli::ReportRow row = cli::measure_report_row(to_positions(shape, doc.rest.rows(), "shape"), doc.rest);
  py::dict out;
  out["max_displacement"] = row.max;
  out["rms_displacement"] = row.rms;
  out["held_vertices"] = row.held_vertices;
  return out;
}

py::array_t<double> selection_weights(const Document& doc, const std::string& spec) {
  const VertexWeights weights = parse_selection_spec(spec, doc.rest);
  py::array_t<double> out(weights.size());
  std::copy(weights.data(), weights.data() + weights.size(), out.mutable_data());
  return out;
}

std::vector<int> part_vertices(const Part& part) {
  std::vector<int> vertices(static_cast<size_t>(part.vertex_count));
  for (int k = 0; k < part.vertex_count; ++k) vertices[static_cast<size_t>(k)] = part.first_vertex + k;
  return vertices;
}

}  // namespace

void bind_document(py::module_& m) {
  py::class_<Part>(m, "Part", "One mesh node of the scene (an instance of a mesh) and its document vertices.")
      .def_readonly("node", &Part::node, "Node name ('node N' when unnamed).")
      .def_readonly("mesh", &Part::mesh, "Name of the mesh it shows; instances of one mesh share it.")
      .def_property_readonly("vertices", [](const Part& p) { return copy_to_numpy(part_vertices(p)); },
                             "Its document vertex indices, int32 (k,), ascending.")
      .def_readonly("sculpts", &Part::sculpts, "The sculpts its mesh carries, in document order.")
      .def("__repr__", [](const Part& p) {
        return "<sculptkit.Part '" + p.node + "' (mesh '" + p.mesh + "'): " + std::to_string(p.vertex_count) +
               " vertices>";
      });
  py::class_<DocumentHandle>(m, "Document",
                             "One character: rest mesh, ordered named sculpts (full positions, not "
                             "deltas) and what is needed to write the file back the way it came in.")
      .def_property_readonly("path", [](const DocumentHandle& d) { return d.doc.path; },
                             "The file it was loaded from.")
      .def_property_readonly("format", [](const DocumentHandle& d) { return format_name(d.doc.format); },
                             "'obj', 'gltf', 'glb' or 'usd'.")
      .def_property_readonly("num_vertices", [](const DocumentHandle& d) { return d.doc.num_vertices(); })
      .def_property_readonly("topology", [](const DocumentHandle& d) { return TopologyHandle{d.doc.topology}; },
                             "The shared sculptkit.Topology.")
      .def_property_readonly("faces", [](const DocumentHandle& d) { return face_list(*d.doc.topology); },
                             "Faces as a list of lists of vertex indices (a copy), in the file's order.")
      .def_property(
          "rest", [](const DocumentHandle& d) { return copy_to_numpy(d.doc.rest); },
          [](DocumentHandle& d, const py::handle& rest) { d.doc.set_rest(to_positions(rest, d.doc.rest.rows(), "rest")); },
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
      .def_property_readonly("parts", [](const DocumentHandle& d) { return document_parts(d.doc); },
                             "The scene's parts (mesh nodes) in scene order; an OBJ is one part.")
      .def_property_readonly("warnings", [](const DocumentHandle& d) { return d.doc.warnings; },
                             "Non-fatal problems found while loading.")
      .def("sculpt", [](const DocumentHandle& d, const std::string& name) {
             const int index = d.doc.find_sculpt(name);
             if (index < 0) throw Error(d.doc.path, "has no sculpt named '" + name + "'");
             return to_numpy(d.doc.sculpt_positions(index));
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
           "input's layout; .gltf/.glb: rest + sculpts as morph targets; .usd/.usda/.usdc: an edit of the "
           "stage it was read from, or a new stage with blend shapes). Atomic (temporary file + "
           "rename), and refuses to overwrite the file it was loaded from, like sculptkit-cli. Returns "
           "the write's warnings (a glTF mesh shared by instances edited differently: the first "
           "instance's edit is written), one line each naming the file.")
      .def("write_obj_shape", [](const DocumentHandle& d, const py::handle& shape, const std::string& path) {
             write_obj_shape(d.doc, shape, path);
           },
           py::arg("positions"), py::arg("path"),
           "Writes one shape (n, 3) as an OBJ in the document's own layout (faces, UVs, groups), "
           "atomically, as sculptkit-cli transfer writes each sculpt of the OBJ route.")
      .def("report_row", [](const DocumentHandle& d, const py::handle& shape) { return report_row(d.doc, shape); },
           py::arg("shape"),
           "The transfer report's measures of a transferred shape (n, 3) against this rest: a dict "
           "of max_displacement, rms_displacement and held_vertices (rows exactly at the rest), as "
           "sculptkit-cli transfer --report computes them.")
      .def("selection_weights", [](const DocumentHandle& d, const std::string& spec) {
             return selection_weights(d.doc, spec);
           },
           py::arg("spec"),
           "Weights (n,) of a selection spec as the CLI's --mask reads it against this rest: 'all', "
           "'sphere:x,y,z,r' or 'file:PATH'.")
      .def("__repr__", [](const DocumentHandle& d) {
        return "<sculptkit.Document '" + d.doc.path + "': " + std::to_string(d.doc.num_vertices()) +
               " vertices, " + std::to_string(d.doc.sculpts.size()) + " sculpts>";
      });

  m.def("load", &load, py::arg("path"),
        "Loads a .obj, .gltf, .glb or USD (.usd/.usda/.usdc/.usdz) file (glTF vertices welded, quads "
        "recovered, morph targets and UsdSkel blend shapes as named full-position sculpts). Raises sculptkit.Error naming the file.");
  m.def("load_sculpt_set", &load_set, py::arg("rest_path"), py::arg("sculpt_paths"),
        "load_sculpt_set(rest_path, sculpt_paths) -> Document\n\nThe rest file with one sculpt per "
        "sculpt file, named after its file (no extension), as sculptkit-cli transfer --source-rest/"
        "--sculpt reads them; raises sculptkit.Error on other connectivity or a repeated name.");
}

}  // namespace sk::python
