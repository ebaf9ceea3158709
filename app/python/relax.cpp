// sculptkit.Relax: rest-aware Relax (§4 of "Sculpt Processing for Character Rigging", after de
// Goes et al. 2018) with its rest precompute and region cache kept between calls (core/tools/relax).
#include <mutex>

#include "app/python/arrays.h"
#include "app/python/bindings.h"
#include "core/base/error.h"
#include "core/tools/relax/relax.h"

namespace sk::python {

namespace {

struct RelaxHandle {
  TopologyPtr topology;
  std::unique_ptr<Relaxer> relaxer;
  std::mutex mutex;  // one relax at a time per object
  RelaxStats last;
};

std::unique_ptr<RelaxHandle> make_relax(const TopologyHandle& topology, const py::handle& rest) {
  auto handle = std::make_unique<RelaxHandle>();
  handle->topology = topology.topology;
  const Positions rest_positions = to_positions(rest, topology.num_vertices(), "rest");
  py::gil_scoped_release unlocked;
  handle->relaxer = std::make_unique<Relaxer>(topology.topology, rest_positions);
  return handle;
}

py::array_t<double> relax(RelaxHandle& self, const py::handle& shape, const py::handle& weights,
                          int iterations, double step, double alpha, double volume, bool pin_border,
                          const std::string& solver, int implicit_steps, int rotation_interval,
                          int threads) {
  const Eigen::Index rows = self.topology->num_vertices();
  Positions out = to_positions(shape, rows, "shape");
  const VertexWeights selection = to_weights(weights, rows, "weights");
  RelaxOptions options;
  options.iterations = iterations;
  options.step = step;
  options.alpha = alpha;
  options.volume = volume;
  options.pin_border = pin_border;
  options.solver = parse_relax_solver(solver, "solver");
  options.implicit_steps = implicit_steps;
  options.rotation_interval = rotation_interval;
  options.threads = threads;
  {
    py::gil_scoped_release unlocked;
    std::lock_guard lock(self.mutex);
    RelaxStats stats;
    self.relaxer->relax_in_place(out, selection, options, &stats);
    self.last = stats;
  }
  return to_numpy(std::move(out));
}

RelaxStats last_stats(RelaxHandle& self) {
  py::gil_scoped_release unlocked;
  std::lock_guard lock(self.mutex);
  return self.last;
}

}  // namespace

void bind_relax(py::module_& m) {
  using namespace relax_settings;
  static const std::string relax_doc =
      "relax(shape, weights" + keyword_list(kRelaxSettings) + ") -> float64 (n, 3)\n\n"
      "shape: float64 (n, 3). weights: float64 (n,) in [0, 1], > 0 = selected.\n"
      "alpha: rest influence (1 restores rest detail, 0 span-aware smoothing).\n"
      "volume: 0-1 blend of the surface-constrained step. solver: 'explicit' (sweeps, "
      "against noise) or 'implicit' (converged local/global solve, for slid edge loops).\n"
      "pin_border=False is sculptkit-cli --free-border. Ranges: sculptkit.tool_settings()['relax']. "
      "Releases the GIL.";
  py::class_<RelaxStats>(m, "RelaxStats", "What one Relax.relax() did.")
      .def_readonly("moving_vertices", &RelaxStats::moving_vertices)
      .def_readonly("pinned_border_vertices", &RelaxStats::pinned_border_vertices)
      .def_readonly("rotation_steps", &RelaxStats::rotation_steps)
      .def_readonly("factorizations", &RelaxStats::factorizations)
      .def("__repr__", [](const RelaxStats& s) {
        return "<sculptkit.RelaxStats " + std::to_string(s.moving_vertices) + " moving>";
      });

  py::class_<RelaxHandle>(m, "Relax",
                          "Rest-aware Relax (Pixar, 'Sculpt Processing for Character Rigging', "
                          "section 4, after de Goes et al. 2018): restores the rest shape's detail "
                          "and edge-span layout inside a selection.")
      .def(py::init(&make_relax), py::arg("topology"), py::arg("rest"),
           "Relax(topology, rest)\n\nrest: float64 (n, 3); precomputes the span-aware weights.")
      .def("relax", &relax, py::arg("shape"), py::arg("weights"), setting_arg(iterations),
           setting_arg(step), setting_arg(alpha), setting_arg(volume), setting_arg(pin_border),
           setting_arg(solver), setting_arg(implicit_steps), setting_arg(rotation_interval),
           setting_arg(threads), relax_doc.c_str())
      .def_property_readonly("last_stats", &last_stats, "RelaxStats of the last relax().");
}

}  // namespace sk::python
