// sculptkit.TransferTarget: Sculpt Transfer's per-target precompute (the factored edge
// Laplacian), then any number of source sculpts by back-substitution (core/tools/transfer).
#include <pybind11/stl.h>

#include <mutex>

#include "app/python/arrays.h"
#include "app/python/bindings.h"
#include "core/base/error.h"
#include "core/tools/transfer/transfer.h"

namespace sk::python {

namespace {

struct TransferHandle {
  TopologyPtr topology;
  std::unique_ptr<TransferTarget> target;
  std::mutex mutex;  // one transfer at a time per target
  int degenerate_target_faces = 0, degenerate_source_faces = 0;
};

std::unique_ptr<TransferHandle> make_target(const TopologyHandle& topology, const py::handle& rest,
                                            const std::string& name) {
  auto handle = std::make_unique<TransferHandle>();
  handle->topology = topology.topology;
  const Positions target_rest = to_positions(rest, topology.num_vertices(), "target_rest");
  py::gil_scoped_release unlocked;
  handle->target = std::make_unique<TransferTarget>(
      precompute_transfer_target(topology.topology, target_rest, name));
  return handle;
}

// Source sculpts from a dict (name -> positions) or a sequence of positions, validated.
std::vector<Positions> source_shapes(const py::handle& sculpts, Eigen::Index rows,
                                     std::vector<std::string>& names) {
  std::vector<Positions> shapes;
  if (py::isinstance<py::dict>(sculpts)) {
    for (const auto& [name, shape] : py::reinterpret_borrow<py::dict>(sculpts)) {
      names.push_back(py::str(name));
      shapes.push_back(to_positions(shape, rows, "sculpt '" + names.back() + "'"));
    }
  } else if (py::isinstance<py::sequence>(sculpts) && !py::isinstance<py::array>(sculpts)) {
    for (const auto shape : py::reinterpret_borrow<py::sequence>(sculpts))
      shapes.push_back(to_positions(shape, rows, "sculpt " + std::to_string(shapes.size())));
  } else {
    throw Error("sculpts", "expected a dict {name: positions} or a list of positions");
  }
  return shapes;
}

// The options, range-checked against the transfer settings table (core).
TransferOptions read_options(const std::string& method, const py::object& mask, bool hold_static,
                             double static_tolerance, int threads, Eigen::Index rows) {
  TransferOptions options;
  options.method = parse_transfer_method(method, "method");
  options.hold_static_vertices = hold_static;
  options.static_tolerance = static_tolerance;
  options.threads = threads;
  if (!mask.is_none()) options.mask = to_weights(mask, rows, "mask");
  check_transfer_options(options);
  return options;
}

py::object transfer(TransferHandle& self, const py::handle& source_rest, const py::handle& sculpts,
                    const std::string& method, const py::object& mask, bool hold_static,
                    double static_tolerance, int threads) {
  const Eigen::Index rows = self.topology->num_vertices();
  const Positions rest = to_positions(source_rest, rows, "source_rest");
  std::vector<std::string> names;
  const std::vector<Positions> shapes = source_shapes(sculpts, rows, names);
  const TransferOptions options = read_options(method, mask, hold_static, static_tolerance, threads, rows);
  std::vector<const Positions*> pointers;
  for (const auto& s : shapes) pointers.push_back(&s);
  TransferResult result;
  {
    py::gil_scoped_release unlocked;
    std::lock_guard lock(self.mutex);
    result = transfer_sculpts(*self.target, rest, pointers, options);
    self.degenerate_target_faces = result.degenerate_target_faces;
    self.degenerate_source_faces = result.degenerate_source_faces;
  }
  if (names.empty()) {
    py::list out;
    for (auto& s : result.sculpts) out.append(to_numpy(std::move(s)));
    return out;
  }
  py::dict out;
  for (size_t i = 0; i < names.size(); ++i) out[py::str(names[i])] = to_numpy(std::move(result.sculpts[i]));
  return out;
}

}  // namespace

void bind_transfer(py::module_& m) {
  using namespace transfer_settings;
  const Setting after_mask[] = {hold_static_vertices, static_tolerance, threads};
  static const std::string transfer_doc =
      "transfer(source_rest, sculpts" + keyword_list(std::span(&method, 1)) + ", mask=None" +
      keyword_list(after_mask) + ")\n\n"
      "source_rest: float64 (n, 3), the source character's rest (same connectivity).\n"
      "sculpts: dict {name: (n, 3)} -> returns a dict with the same names in the same order; "
      "or a list of (n, 3) -> returns a list.\n"
      "method: 'pixar' (F = R F_bar R^T) or 'sp04' (Sumner-Popovic 2004).\n"
      "mask: optional float64 (n,) weights in [0, 1] blending with the target rest.\n"
      "hold_static_vertices: False = sculptkit-cli --anchor-static.\n"
      "Releases the GIL while solving.";
  py::class_<TransferHandle>(m, "TransferTarget",
                             "Sculpt Transfer (Pixar, 'Sculpt Processing for Character Rigging', "
                             "section 2) onto one target character.\n\nThe constructor factors the "
                             "target's edge Laplacian once; transfer() then refits any number of "
                             "source sculpts by back-substitution.")
      .def(py::init(&make_target), py::arg("topology"), py::arg("target_rest"),
           py::arg("name") = "target",
           "TransferTarget(topology, target_rest, name='target')\n\ntarget_rest: float64 (n, 3). "
           "name: how errors refer to the target.")
      .def("transfer", &transfer, py::arg("source_rest"), py::arg("sculpts"),
           setting_arg(method), py::arg("mask") = py::none(), setting_arg(hold_static_vertices),
           setting_arg(static_tolerance), setting_arg(threads), transfer_doc.c_str())
      .def_property_readonly("degenerate_target_faces",
                             [](const TransferHandle& t) { return t.degenerate_target_faces; },
                             "Of the last transfer: target faces with weight 0.")
      .def_property_readonly("degenerate_source_faces",
                             [](const TransferHandle& t) { return t.degenerate_source_faces; },
                             "Of the last transfer: source faces that took a neighbour's transform.");
}

}  // namespace sk::python
