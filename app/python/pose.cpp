// sculptkit.Document's pose methods: the animations of a skinned glTF character, the mesh posed
// by one of them at a time (or the bind pose), and a posed mesh fixed elsewhere stored as a
// rest-space corrective (core/rig, core/tools/corrective).
#include <pybind11/stl.h>

#include "app/python/arrays.h"
#include "app/python/bindings.h"
#include "core/rig/pose.h"
#include "core/tools/corrective/corrective.h"

namespace sk::python {

namespace {

// Per animation of the file: name → (first, last) key time in seconds.
std::map<std::string, std::pair<double, double>> animations(const DocumentHandle& d) {
  read_rig(d.doc);  // the same refusal as the posing calls for a character without a skin
  std::map<std::string, std::pair<double, double>> out;
  for (const AnimationInfo& a : document_animations(d.doc)) out[a.name] = {a.first, a.last};
  return out;
}

using Weights = std::map<std::string, double>;

// The pose with the given morph weights instead of the file's.
Pose weighted_pose(const Document& doc, const Rig& rig, const std::string& pose, const Weights& weights) {
  Pose p = evaluate_pose(doc, rig, parse_pose_spec(pose));
  for (const auto& [name, w] : weights) set_shape_weight(doc, p, name, w);
  return p;
}

py::array_t<double> posed(const DocumentHandle& d, const std::string& pose, const Weights& weights) {
  Positions out;
  {
    py::gil_scoped_release unlocked;
    const Rig rig = read_rig(d.doc);
    out = posed_positions(d.doc, rig, weighted_pose(d.doc, rig, pose, weights));
  }
  return to_numpy(std::move(out));
}

py::dict add_corrective(DocumentHandle& d, const std::string& name, const std::string& pose,
                        const py::handle& fixed_posed, double static_tolerance, const Weights& weights) {
  const Positions fixed = to_positions(fixed_posed, d.doc.rest.rows(), "fixed_posed");
  CorrectiveStats stats;
  {
    py::gil_scoped_release unlocked;
    const Rig rig = read_rig(d.doc);
    const Pose p = weighted_pose(d.doc, rig, pose, weights);
    CorrectiveOptions options;
    options.static_tolerance = static_tolerance;
    const Positions sculpt = corrective_sculpt(d.doc, rig, p, fixed, options, &stats);
    add_corrective(d.doc, name, sculpt, rig, p);
  }
  py::dict out;
  out["moved"] = stats.moved;
  out["regularised"] = stats.regularised;
  out["max_residual"] = stats.max_residual;
  out["max_inverted_residual"] = stats.max_inverted_residual;
  return out;
}

}  // namespace

void bind_pose(py::module_& m) {
  auto document = py::reinterpret_borrow<py::class_<DocumentHandle>>(m.attr("Document"));
  document
      .def_property_readonly("animations", &animations,
                             "Per animation of the skinned glTF character: name -> (first, last) key time, s.")
      .def("posed", &posed, py::arg("pose") = "bind", py::arg("weights") = Weights{},
           "The character posed by 'NAME@SECONDS' (or 'bind'): morph targets at their weights at\n"
           "that time (or as given in `weights`, sculpt name -> weight), then linear blend skinning. Raises sculptkit.Error for an unknown animation,\n"
           "a time outside it or a character without a skin.")
      .def("add_corrective", &add_corrective, py::arg("name"), py::arg("pose"), py::arg("fixed_posed"),
           py::arg("static_tolerance") = 0.0, py::arg("weights") = Weights{},
           "Stores `fixed_posed` (the character in `pose`, fixed) as the rest-space corrective `name`:\n"
           "a sculpt that, skinned with the pose's shapes, gives `fixed_posed`; the pose goes to the\n"
           "mesh extras (sculptkit_corrective_poses) on save. `weights` as in posed(). Returns the inversion's report: moved,\n"
           "regularised (near-singular vertices), max_residual, max_inverted_residual.");
}

}  // namespace sk::python
