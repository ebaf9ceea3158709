// sculptkit-cli bandage: replace a selected region by the smooth fill of core/bandage.h.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "atomic_file.h"
#include "bandage.h"
#include "commands.h"
#include "error.h"
#include "io.h"
#include "selection.h"

namespace sk::cli {

const char* const kBandageUsage =
    "usage:\n"
    "  sculptkit-cli bandage --mesh IN -o OUT --select SPEC [--rest REST] [--sculpt NAME]\n"
    "                        [--power 1|2|3] [--laplacian polygon|uniform]\n"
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
    "  --power K         1 membrane, 2 thin plate (default), 3 minimal variation\n"
    "  --laplacian L     polygon (Bunge et al. 2020, default) or uniform (graph Laplacian)\n";

namespace {

BandageOptions read_options(Args& args) {
  BandageOptions o;
  o.power = args.integer("--power", o.power);
  if (o.power < 1 || o.power > 3) throw UsageError("--power must be 1, 2 or 3");
  const std::string kind = args.value("--laplacian").value_or("polygon");
  const auto parsed = parse_laplacian_kind(kind);
  if (!parsed) throw UsageError("--laplacian expects polygon or uniform, got '" + kind + "'");
  o.laplacian = *parsed;
  return o;
}

bool is_obj(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".obj";
}

}  // namespace

int run_bandage(Args& args) {
  const std::string mesh_path = args.required("--mesh");
  const std::string out_path = args.required("-o");
  const std::string spec = args.required("--select");
  const auto rest_path = args.value("--rest");
  const auto sculpt_name = args.value("--sculpt");
  const BandageOptions options = read_options(args);
  args.finish();
  if (same_file(out_path, mesh_path))
    throw Error(out_path, "refusing to overwrite the input " + mesh_path);
  if (rest_path && same_file(out_path, *rest_path))
    throw Error(out_path, "refusing to overwrite the input " + *rest_path);

  Document doc = load_document(mesh_path);
  Positions rest = doc.rest;
  if (rest_path) {
    const Document rest_doc = load_document(*rest_path);
    if (!rest_doc.topology->same_connectivity(*doc.topology))
      throw Error(mesh_path, "connectivity differs from the rest " + *rest_path +
                                 " (first differing face " +
                                 std::to_string(rest_doc.topology->first_differing_face(*doc.topology)) +
                                 ")");
    rest = rest_doc.rest;
  }
  Positions* shape = &doc.rest;
  if (sculpt_name) {
    const int index = doc.find_sculpt(*sculpt_name);
    if (index < 0) throw Error(mesh_path, "has no sculpt named '" + *sculpt_name + "'");
    shape = &doc.sculpts[static_cast<size_t>(index)].positions;
  }
  const VertexWeights selection = parse_selection_spec(spec, *shape);

  const auto start = std::chrono::steady_clock::now();
  BandageSolver solver(doc.topology, rest, options);
  const auto precomputed = std::chrono::steady_clock::now();
  BandageStats stats;
  *shape = solver.solve(*shape, selection, &stats);
  if (!stats.message.empty()) std::fprintf(stderr, "sculptkit-cli: bandage: %s\n", stats.message.c_str());

  if (is_obj(out_path))
    write_obj_shape(doc, *shape, out_path);
  else
    save_document(doc, out_path);
  using ms = std::chrono::duration<double, std::milli>;
  std::printf("bandaged %d vertices (power %d, %s Laplacian)\n", stats.free_vertices,
              options.power, laplacian_kind_name(options.laplacian));
  std::printf("time: precompute %.1f ms, factor %.1f ms, solve %.1f ms; wrote %s\n",
              ms(precomputed - start).count(), stats.factor_ms, stats.solve_ms, out_path.c_str());
  return 0;
}

}  // namespace sk::cli
