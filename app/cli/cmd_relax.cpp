// sculptkit-cli relax: rest-aware relaxation of a shape inside a selection (core/relax.h).
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "atomic_file.h"
#include "commands.h"
#include "error.h"
#include "io.h"
#include "relax.h"
#include "selection.h"

namespace sk::cli {

const char* const kRelaxUsage =
    "usage:\n"
    "  sculptkit-cli relax --rest REST --mesh IN -o OUT --select SPEC [--iterations N]\n"
    "                      [--alpha A] [--step H] [--volume B] [--solver explicit|implicit]\n"
    "                      [--sculpt NAME] [--free-border]\n"
    "\n"
    "Relaxes the shape of IN inside the selection towards the detail and edge-span layout of\n"
    "REST (same connectivity). The shape is IN's base mesh, or its sculpt NAME with --sculpt.\n"
    "OUT receives IN with that shape replaced (.obj: only the shape, in IN's layout; .gltf/.glb:\n"
    "the whole document). Files: .obj, .gltf, .glb.\n"
    "\n"
    "  --select SPEC     all | sphere:x,y,z,r | file:PATH (weights 0-1), sphere coordinates are\n"
    "                    those of the shape being relaxed\n"
    "  --iterations N    explicit sweeps (default 20)\n"
    "  --alpha A         rest influence 0-1: 1 restores rest detail, 0 is span-aware smoothing\n"
    "                    (default 1)\n"
    "  --step H          step per sweep, 0 < H <= 1 (default 0.5)\n"
    "  --volume B        0-1, blend of the surface-constrained step that keeps volume (default 0)\n"
    "  --solver S        explicit: Jacobi sweeps, best against noise (default);\n"
    "                    implicit: converged local/global solve, best for slid edge loops and\n"
    "                    large deformations (ignores --iterations, --step, --volume)\n"
    "  --free-border     let selected vertices next to unselected ones move too\n";

namespace {

RelaxSolver parse_solver(const std::string& name) {
  if (name == "explicit") return RelaxSolver::explicit_sweeps;
  if (name == "implicit") return RelaxSolver::implicit_local_global;
  throw UsageError("--solver expects explicit or implicit, got '" + name + "'");
}

RelaxOptions read_options(Args& args) {
  RelaxOptions o;
  o.iterations = args.integer("--iterations", o.iterations);
  o.alpha = args.number("--alpha", o.alpha);
  o.step = args.number("--step", o.step);
  o.volume = args.number("--volume", o.volume);
  o.solver = parse_solver(args.value("--solver").value_or("explicit"));
  o.pin_border = !args.flag("--free-border");
  if (o.iterations < 0) throw UsageError("--iterations must be >= 0");
  if (!(o.alpha >= 0 && o.alpha <= 1)) throw UsageError("--alpha must be in [0, 1]");
  if (!(o.step > 0 && o.step <= 1)) throw UsageError("--step must be in (0, 1]");
  if (!(o.volume >= 0 && o.volume <= 1)) throw UsageError("--volume must be in [0, 1]");
  return o;
}

bool is_obj(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".obj";
}

}  // namespace

int run_relax(Args& args) {
  const std::string rest_path = args.required("--rest");
  const std::string mesh_path = args.required("--mesh");
  const std::string out_path = args.required("-o");
  const std::string spec = args.required("--select");
  const auto sculpt_name = args.value("--sculpt");
  const RelaxOptions options = read_options(args);
  args.finish();
  for (const auto& input : {rest_path, mesh_path})
    if (same_file(out_path, input)) throw Error(out_path, "refusing to overwrite the input " + input);

  const Document rest = load_document(rest_path);
  Document doc = load_document(mesh_path);
  if (!rest.topology->same_connectivity(*doc.topology))
    throw Error(mesh_path, "connectivity differs from the rest " + rest_path + " (first differing face " +
                               std::to_string(rest.topology->first_differing_face(*doc.topology)) + ")");
  Positions* shape = &doc.rest;
  if (sculpt_name) {
    const int index = doc.find_sculpt(*sculpt_name);
    if (index < 0) throw Error(mesh_path, "has no sculpt named '" + *sculpt_name + "'");
    shape = &doc.sculpts[index].positions;
  }
  const VertexWeights selection = parse_selection_spec(spec, *shape);

  const auto start = std::chrono::steady_clock::now();
  Relaxer relaxer(rest.topology, rest.rest);
  const auto precomputed = std::chrono::steady_clock::now();
  RelaxStats stats;
  *shape = relaxer.relax(*shape, selection, options, &stats);
  const auto done = std::chrono::steady_clock::now();

  if (is_obj(out_path))
    write_obj_shape(doc, *shape, out_path);
  else
    save_document(doc, out_path);
  using ms = std::chrono::duration<double, std::milli>;
  std::printf("relaxed %d vertices (%d border vertices pinned, %d selected) with the %s solver\n",
              stats.moving_vertices, stats.pinned_border_vertices,
              static_cast<int>(selected_vertices(selection).size()),
              options.solver == RelaxSolver::implicit_local_global ? "implicit" : "explicit");
  std::printf("time: precompute %.1f ms, relax %.1f ms; wrote %s\n",
              ms(precomputed - start).count(), ms(done - precomputed).count(), out_path.c_str());
  return 0;
}

}  // namespace sk::cli
