// sculptkit-cli relax: rest-aware relaxation of a shape inside a selection (core/relax.h).
#include <chrono>
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/pose_edit.h"
#include "app/cli/shape_output.h"
#include "app/cli/tool_options.h"
#include "core/io/io.h"
#include "core/tools/relax/relax.h"
#include "core/mesh/selection.h"

namespace sk::cli {

const char* const kRelaxUsage =
    "usage:\n"
    "  sculptkit-cli relax --rest REST --mesh IN -o OUT --select SPEC [--iterations N]\n"
    "                      [--alpha A] [--step H] [--volume B] [--solver explicit|implicit]\n"
    "                      [--sculpt NAME] [--parts LIST] [--free-border]\n"
    "                      [--pose NAME@T [--as NAME] [--shape-weight NAME=W ...]]\n"
    "\n"
    "Relaxes the shape of IN inside the selection towards the detail and edge-span layout of\n"
    "REST (same connectivity). The shape is IN's base mesh, or its sculpt NAME with --sculpt.\n"
    "OUT receives IN with that shape replaced (.obj: only the shape, in IN's layout; .gltf/.glb:\n"
    "the whole document). Files: .obj, .gltf, .glb.\n"
    "\n"
    "  --select SPEC     all | sphere:x,y,z,r | file:PATH (weights 0-1), sphere coordinates are\n"
    "                    those of the shape being relaxed\n"
    SK_CLI_PARTS_USAGE SK_CLI_POSE_USAGE
    "  --instances split a glTF mesh shared by nodes the selection edits differently: each such\n"
    "                    node's edit becomes its own mesh (without it the write is refused)\n"
    "Relax settings:\n";

namespace {

RelaxOptions read_options(Args& args) {
  using namespace relax_settings;
  RelaxOptions o;
  o.iterations = static_cast<int>(setting_option(args, iterations));
  o.alpha = setting_option(args, alpha);
  o.step = setting_option(args, step);
  o.volume = setting_option(args, volume);
  o.solver = choice_option(args, solver, parse_relax_solver);
  o.pin_border = setting_option(args, pin_border) != 0;
  return o;
}

}  // namespace

int run_relax(Args& args) {
  const std::string rest_path = args.required("--rest");
  const std::string mesh_path = args.required("--mesh");
  const std::string out_path = args.required("-o");
  const std::string spec = args.required("--select");
  const auto sculpt_name = args.value("--sculpt");
  const auto parts_spec = args.value("--parts");
  PoseEdit pose(args);
  const RelaxOptions options = read_options(args);
  const SaveOptions save = painted_selection_options(args, spec);
  args.finish();
  refuse_to_overwrite(out_path, {rest_path, mesh_path});

  const Document rest = load_document(rest_path);
  Document doc = load_document(mesh_path);
  check_same_connectivity(*doc.topology, mesh_path, *rest.topology, rest_path);
  Positions& shape = pose.shape(doc, sculpt_name, mesh_path);
  const VertexWeights selection =
      scoped_selection(doc, sculpt_name, parts_spec, parse_selection_spec(spec, shape), mesh_path);

  const auto start = std::chrono::steady_clock::now();
  Relaxer relaxer(rest.topology, rest.rest);
  const auto precomputed = std::chrono::steady_clock::now();
  RelaxStats stats;
  relaxer.relax_in_place(shape, selection, options, &stats);
  const auto done = std::chrono::steady_clock::now();

  pose.store(doc, out_path);
  write_edited_shape(doc, shape, out_path, save);
  using ms = std::chrono::duration<double, std::milli>;
  std::printf("relaxed %d vertices (%d border vertices pinned, %d selected) with the %s solver\n",
              stats.moving_vertices, stats.pinned_border_vertices,
              static_cast<int>(selected_vertices(selection).size()),
              relax_solver_name(options.solver));
  std::printf("time: precompute %.1f ms, relax %.1f ms; wrote %s\n",
              ms(precomputed - start).count(), ms(done - precomputed).count(), out_path.c_str());
  return 0;
}

}  // namespace sk::cli
