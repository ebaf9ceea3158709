// sculptkit-cli bandage: replace a selected region by the smooth fill of core/bandage.h.
#include <chrono>
#include <cstdio>

#include "core/tools/bandage/bandage.h"
#include "app/cli/commands.h"
#include "app/cli/pose_edit.h"
#include "app/cli/shape_output.h"
#include "app/cli/tool_options.h"
#include "core/io/io.h"
#include "core/mesh/selection.h"

namespace sk::cli {

const char* const kBandageUsage =
    "usage:\n"
    "  sculptkit-cli bandage --mesh IN -o OUT --select SPEC [--rest REST] [--sculpt NAME]\n"
    "                        [--parts LIST] [--pose NAME@T [--as NAME] [--shape-weight NAME=W ...]]\n"
    "                        [--power 1|2|3] [--laplacian polygon|uniform] [--keep-volume]\n"
    "\n"
    "Replaces the selected vertices of a shape by the surface minimising the Laplacian energy\n"
    "of the whole mesh, with every unselected vertex fixed (C^(power-1) across the border).\n"
    "Soft weights blend the fill with the input. The shape is IN's base mesh, or its sculpt\n"
    "NAME with --sculpt (the output then keeps IN's rest). The Laplacian is built on REST's\n"
    "base mesh (same connectivity) if given, else on IN's base mesh. OUT receives IN with that\n"
    "shape replaced (.obj: only the shape, in IN's layout; .gltf/.glb: the whole document).\n"
    "\n"
    "  --select SPEC     all | sphere:x,y,z,r | file:PATH (weights 0-1); sphere coordinates are\n"
    "                    those of the shape being fixed. A selection must leave at least one\n"
    "                    vertex of every connected component unselected.\n"
    SK_CLI_PARTS_USAGE SK_CLI_POSE_USAGE
    "  --instances split a glTF mesh shared by nodes the selection edits differently: each such\n"
    "                    node's edit becomes its own mesh (without it the write is refused)\n"
    "Bandage settings:\n";

namespace {

BandageOptions read_options(Args& args) {
  using namespace bandage_settings;
  BandageOptions o;
  o.power = static_cast<int>(setting_option(args, power));
  o.laplacian = choice_option(args, laplacian, parse_laplacian_kind);
  o.keep_volume = setting_option(args, keep_volume) != 0;
  return o;
}

}  // namespace

int run_bandage(Args& args) {
  const std::string mesh_path = args.required("--mesh");
  const std::string out_path = args.required("-o");
  const std::string spec = args.required("--select");
  const auto rest_path = args.value("--rest");
  const auto sculpt_name = args.value("--sculpt");
  const auto parts_spec = args.value("--parts");
  PoseEdit pose(args);
  const BandageOptions options = read_options(args);
  const SaveOptions save = painted_selection_options(args, spec);
  args.finish();
  refuse_to_overwrite(out_path, {mesh_path, rest_path.value_or(mesh_path)});

  Document doc = load_document(mesh_path);
  Positions rest = doc.rest;
  if (rest_path) {
    const Document rest_doc = load_document(*rest_path);
    check_same_connectivity(*doc.topology, mesh_path, *rest_doc.topology, *rest_path);
    rest = rest_doc.rest;
  }
  Positions& shape = pose.shape(doc, sculpt_name, mesh_path);
  const VertexWeights selection =
      scoped_selection(doc, sculpt_name, parts_spec, parse_selection_spec(spec, shape), mesh_path);

  const auto start = std::chrono::steady_clock::now();
  BandageSolver solver(doc.topology, rest, options);
  const auto precomputed = std::chrono::steady_clock::now();
  BandageStats stats;
  shape = solver.solve(shape, selection, &stats);
  if (!stats.message.empty()) std::fprintf(stderr, "sculptkit-cli: bandage: %s\n", stats.message.c_str());

  pose.store(doc, out_path);
  write_edited_shape(doc, shape, out_path, save);
  using ms = std::chrono::duration<double, std::milli>;
  std::printf("bandaged %d vertices (power %d, %s Laplacian)\n", stats.free_vertices,
              options.power, laplacian_kind_name(options.laplacian));
  if (options.keep_volume && stats.volume_change != 0)
    std::printf("keep volume: added back %.2f%% of the rest volume\n", 100 * stats.volume_change);
  std::printf("time: precompute %.1f ms, factor %.1f ms, solve %.1f ms; wrote %s\n",
              ms(precomputed - start).count(), stats.factor_ms, stats.solve_ms, out_path.c_str());
  return 0;
}

}  // namespace sk::cli
