// sculptkit.Bandage: Bandage (§3 of "Sculpt Processing for Character Rigging") with its solver
// kept between calls, so a repeated or slightly changed selection reuses the cached factor the
// way the app's live tool does (core/tools/bandage).
#include <algorithm>
#include <mutex>

#include "app/python/arrays.h"
#include "app/python/bindings.h"
#include "core/base/error.h"
#include "core/tools/bandage/bandage.h"
#include "core/tools/solver_cache.h"

namespace sk::python {

namespace {

struct BandageHandle {
  TopologyPtr topology;
  Positions rest;
  SolverCache<BandageSolver> solver{kBandageSettings};  // the factor is kept across reconfigure()
  std::mutex mutex;  // BandageSolver is not thread-safe: one solve at a time per object
  BandageStats last;

  // Takes these options, keeping the solver when it serves them (solver_cache.h); true when
  // it was kept. Takes the mutex.
  // Bad options are refused before the cache drops the current solver.
  bool configure(const BandageOptions& options) {
    check_bandage_options(options);
    std::lock_guard lock(mutex);
    solver.get(topology.get(), setting_values(options), [&] {
      return std::make_unique<BandageSolver>(topology, rest, options);
    }).set_keep_volume(options.keep_volume);
    return solver.reused();
  }
};

BandageOptions read_options(int power, const std::string& laplacian, bool keep_volume) {
  BandageOptions options;
  options.power = power;
  options.laplacian = parse_laplacian_kind(laplacian, "laplacian");
  options.keep_volume = keep_volume;
  return options;
}

std::unique_ptr<BandageHandle> make_bandage(const TopologyHandle& topology, const py::handle& rest,
                                            int power, const std::string& laplacian, bool keep_volume) {
  const BandageOptions options = read_options(power, laplacian, keep_volume);
  auto handle = std::make_unique<BandageHandle>();
  handle->topology = topology.topology;
  handle->rest = to_positions(rest, topology.num_vertices(), "rest");
  py::gil_scoped_release unlocked;
  handle->configure(options);
  return handle;
}

bool reconfigure(BandageHandle& self, int power, const std::string& laplacian, bool keep_volume) {
  const BandageOptions options = read_options(power, laplacian, keep_volume);
  py::gil_scoped_release unlocked;
  return self.configure(options);
}

py::array_t<double> solve(BandageHandle& self, const py::handle& shape, const py::handle& weights) {
  const Eigen::Index rows = self.topology->num_vertices();
  const Positions current = to_positions(shape, rows, "shape");
  const VertexWeights selection = to_weights(weights, rows, "weights");
  Positions out;
  {
    py::gil_scoped_release unlocked;
    std::lock_guard lock(self.mutex);
    BandageStats stats;
    out = self.solver.current()->solve(current, selection, &stats);
    self.last = stats;
  }
  return to_numpy(std::move(out));
}

// "solve_only" for DirichletUpdate::solve_only: a Python identifier.
std::string update_name(DirichletUpdate update) {
  std::string name = dirichlet_update_name(update);
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

BandageStats last_stats(BandageHandle& self) {
  py::gil_scoped_release unlocked;
  std::lock_guard lock(self.mutex);
  return self.last;
}

}  // namespace

void bind_bandage(py::module_& m) {
  static const std::string init_doc =
      "Bandage(topology, rest" + keyword_list(kBandageSettings) + ")\n\n"
      "rest: float64 (n, 3), the geometry the Laplacian is built on.\n"
      "power: 1 membrane, 2 thin plate, 3 minimal variation.\n"
      "laplacian: 'polygon' (Bunge et al. 2020) or 'uniform'.\n"
      "keep_volume: restore the rest volume of every closed part the fill touches.";
  py::class_<BandageStats>(m, "BandageStats", "What one Bandage.solve() did and cost.")
      .def_property_readonly("update", [](const BandageStats& s) { return update_name(s.update); },
                             "'none' (nothing solved), 'solve_only' (same free set: back-substitution "
                             "only), 'update' (rows added/removed in the cached factor) or 'refactor'.")
      .def_readonly("free_vertices", &BandageStats::free_vertices)
      .def_readonly("added", &BandageStats::added)
      .def_readonly("removed", &BandageStats::removed)
      .def_readonly("volume_change", &BandageStats::volume_change)
      .def_readonly("volume_steps", &BandageStats::volume_steps)
      .def_readonly("region_vertices", &BandageStats::region_vertices)
      .def_readonly("factor_entries", &BandageStats::factor_entries)
      .def_readonly("factor_ms", &BandageStats::factor_ms)
      .def_readonly("solve_ms", &BandageStats::solve_ms)
      .def_readonly("total_ms", &BandageStats::total_ms)
      .def_readonly("message", &BandageStats::message)
      .def("__repr__", [](const BandageStats& s) {
        return "<sculptkit.BandageStats " + update_name(s.update) + ", " +
               std::to_string(s.free_vertices) + " free>";
      });

  py::class_<BandageHandle>(m, "Bandage",
                            "Bandage (Pixar, 'Sculpt Processing for Character Rigging', section 3): "
                            "replaces a selected region by the surface minimising the Laplacian "
                            "energy of the whole mesh, every unselected vertex fixed.\n\n"
                            "Keep one object per character: it caches the factor of the last free "
                            "set, so repeating or slightly changing the selection is cheap.")
      .def(py::init(&make_bandage), py::arg("topology"), py::arg("rest"),
           setting_arg(bandage_settings::power), setting_arg(bandage_settings::laplacian),
           setting_arg(bandage_settings::keep_volume), init_doc.c_str())
      .def("solve", &solve, py::arg("shape"), py::arg("weights"),
           "solve(shape, weights) -> float64 (n, 3)\n\n"
           "shape: float64 (n, 3), the pose or sculpt to fix. weights: float64 (n,) in [0, 1], > 0 "
           "= free; the fill is blended with the input by the weight, unselected rows are copied "
           "bit for bit. Releases the GIL; last_stats describes the call.")
      .def("reconfigure", &reconfigure, py::arg("power"), py::arg("laplacian"),
           py::arg("keep_volume"),
           "reconfigure(power, laplacian, keep_volume) -> bool\n\n"
           "Takes these settings, keeping the factor unless one it depends on (power, laplacian) "
           "changed; True when it was kept. The rule is the app's live tool's.")
      .def_property(
          "keep_volume", [](const BandageHandle& b) { return b.solver.current()->options().keep_volume; },
          [](BandageHandle& b, bool on) {
            py::gil_scoped_release unlocked;
            std::lock_guard lock(b.mutex);
            b.solver.current()->set_keep_volume(on);
          },
          "Switchable without losing the factor.")
      .def_property_readonly("power", [](const BandageHandle& b) { return b.solver.current()->options().power; })
      .def_property_readonly("laplacian", [](const BandageHandle& b) {
        return std::string(laplacian_kind_name(b.solver.current()->options().laplacian));
      })
      .def_property_readonly("last_stats", &last_stats, "BandageStats of the last solve().");
}

}  // namespace sk::python
