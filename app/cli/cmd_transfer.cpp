// sculptkit-cli transfer: refit a source character's sculpts onto a target character.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>

#include "app/cli/commands.h"
#include "core/base/error.h"
#include "core/io/io.h"
#include "core/mesh/selection.h"
#include "app/cli/shape_output.h"
#include "core/tools/transfer/transfer.h"

namespace sk::cli {

const char* const kTransferUsage =
    "usage:\n"
    "  sculptkit-cli transfer --source SRC.gltf --target TGT.gltf -o OUT.gltf\n"
    "                         [--method pixar|sp04] [--only NAME,NAME] [--mask SPEC] [--anchor-static]\n"
    "  sculptkit-cli transfer --source-rest SRC_REST.obj --sculpt POSE.obj [--sculpt POSE2.obj ...]\n"
    "                         --target-rest TGT_REST.obj --out-dir DIR [--method pixar|sp04] [--mask SPEC]\n"
    "                         [--anchor-static]\n"
    "\n"
    "Refits the source's sculpts onto the target (same connectivity, any shape and orientation).\n"
    "glTF route: the source's morph targets (or those named by --only) are transferred and written\n"
    "as the target's morph targets with the same names (replacing same-named ones) to OUT.\n"
    "OBJ route: each sculpt is written as DIR/<sculpt file name> in the target's vertex order,\n"
    "with the target's faces, UVs and groups.\n"
    "\n"
    "  --method pixar   rest-aligned transfer F = R F̄ Rᵀ (default)\n"
    "  --method sp04    Sumner–Popović 2004 (F = F̄, ignores the target's orientation)\n"
    "  --mask SPEC      blend with the target rest: all | sphere:x,y,z,r | file:PATH (weights\n"
    "                   0–1, in target coordinates)\n"
    "  --anchor-static  one factorization for every sculpt: vertices a sculpt leaves in place only\n"
    "                   fix the part's translation and may drift slightly (faster on big batches)\n"
    "\n"
    "Per connected part: vertices the sculpt leaves in place stay exactly at the target rest (parts\n"
    "it does not touch are copied bit for bit); a part it moves entirely moves by the rotated\n"
    "displacement.\n";

namespace {

namespace fs = std::filesystem;

// One line on stderr, rewritten in place with \r, only when stderr is a terminal.
TransferProgress progress_line(int num_sculpts) {
  if (!::isatty(STDERR_FILENO)) return {};
  return [num_sculpts](double fraction) {
    std::fprintf(stderr, "\rtransfer: %3d%% of %d sculpts", int(100 * fraction + 0.5), num_sculpts);
    if (fraction >= 1.0) std::fputc('\n', stderr);
    std::fflush(stderr);
    return true;
  };
}

bool has_gltf_extension(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".gltf" || ext == ".glb";
}

// Every option of both routes, read up front so the route can follow from what was given.
struct TransferArgs {
  std::optional<std::string> source, target, output, only;               // glTF route
  std::optional<std::string> source_rest, target_rest, out_dir;          // OBJ route
  std::vector<std::string> sculpts;
  std::optional<std::string> mask;
  TransferOptions options;
};

TransferArgs read_args(Args& args) {
  TransferArgs a;
  a.source = args.value("--source");
  a.target = args.value("--target");
  a.output = args.value("-o");
  a.only = args.value("--only");
  a.source_rest = args.value("--source-rest");
  a.target_rest = args.value("--target-rest");
  a.out_dir = args.value("--out-dir");
  a.sculpts = args.values("--sculpt");
  a.mask = args.value("--mask");
  a.options.method = parse_transfer_method(args.value("--method").value_or("pixar"), "--method");
  a.options.hold_static_vertices = !args.flag("--anchor-static");
  args.finish();
  return a;
}

std::string need(const std::optional<std::string>& value, const char* name) {
  if (!value) throw UsageError(std::string("missing ") + name);
  return *value;
}

struct Timed {
  TransferTarget target;
  double seconds;
};

Timed precompute(const Document& target) {
  auto start = std::chrono::steady_clock::now();
  TransferTarget t = precompute_transfer_target(target.topology, target.rest, target.path);
  return {std::move(t), std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

void print_summary(const Document& target, const Timed& pre, const TransferResult& result,
                   const TransferOptions& options, double solve_seconds) {
  std::printf("transferred %zu sculpts (%s) onto %s: %d vertices, %d faces, %d parts\n",
              result.sculpts.size(), transfer_method_name(options.method), target.path.c_str(),
              target.num_vertices(), target.topology->num_faces(), pre.target.num_components());
  std::printf("degenerate faces: %d in the target (weight 0), %d in the source (neighbour transform)\n",
              result.degenerate_target_faces, result.degenerate_source_faces);
  std::printf("time: factor %.3f s, transfer %.3f s\n", pre.seconds, solve_seconds);
}

TransferResult run_timed(const Timed& pre, const Positions& source_rest,
                         const std::vector<const Positions*>& sculpts, const TransferOptions& options,
                         double& seconds) {
  auto start = std::chrono::steady_clock::now();
  TransferResult result = transfer_sculpts(pre.target, source_rest, sculpts, options,
                                           progress_line(static_cast<int>(sculpts.size())));
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

int run_gltf_route(const TransferArgs& a) {
  const std::string source_path = need(a.source, "--source");
  const std::string target_path = need(a.target, "--target");
  const std::string output = need(a.output, "-o");
  if (a.source_rest || a.target_rest || a.out_dir || !a.sculpts.empty())
    throw UsageError("--source/--target/-o cannot be mixed with the OBJ route's options");
  const auto& only = a.only;
  const auto& mask = a.mask;
  TransferOptions options = a.options;
  if (!has_gltf_extension(output))
    throw UsageError("-o must name a .gltf or .glb file (use the OBJ route with --out-dir for OBJ)");
  refuse_to_overwrite(output, {source_path, target_path});

  const Document source = load_document(source_path);
  Document target = load_document(target_path);
  check_same_connectivity(*source.topology, source_path, *target.topology, target_path);
  if (mask) options.mask = parse_selection_spec(*mask, target.rest);

  std::vector<const Sculpt*> chosen;
  if (only) {
    for (const auto& name : split_list(*only)) {
      const int index = source.find_sculpt(name);
      if (index < 0) throw Error(source_path, "has no sculpt named '" + name + "'");
      chosen.push_back(&source.sculpts[index]);
    }
  } else {
    for (const auto& s : source.sculpts) chosen.push_back(&s);
  }
  if (chosen.empty()) throw Error(source_path, "has no sculpts (morph targets) to transfer");

  const Timed pre = precompute(target);
  std::vector<const Positions*> positions;
  for (const Sculpt* s : chosen) positions.push_back(&s->positions);
  double seconds = 0;
  const TransferResult result = run_timed(pre, source.rest, positions, options, seconds);
  for (size_t i = 0; i < chosen.size(); ++i) {
    const int existing = target.find_sculpt(chosen[i]->name);
    if (existing >= 0) target.sculpts[existing].positions = result.sculpts[i];
    else target.sculpts.push_back({chosen[i]->name, result.sculpts[i]});
  }
  save_document(target, output);
  print_summary(target, pre, result, options, seconds);
  std::printf("wrote %s\n", output.c_str());
  return 0;
}

int run_obj_route(const TransferArgs& a) {
  const std::string source_rest_path = need(a.source_rest, "--source-rest");
  const std::vector<std::string>& sculpt_paths = a.sculpts;
  const std::string target_path = need(a.target_rest, "--target-rest");
  const std::string out_dir = need(a.out_dir, "--out-dir");
  if (a.target || a.output || a.only)
    throw UsageError("--source-rest/--sculpt/--target-rest/--out-dir cannot be mixed with the glTF route's options");
  const auto& mask = a.mask;
  TransferOptions options = a.options;
  if (sculpt_paths.empty()) throw UsageError("give at least one --sculpt");

  std::vector<std::string> inputs = sculpt_paths;
  inputs.push_back(source_rest_path);
  inputs.push_back(target_path);
  std::vector<std::string> outputs;
  std::set<std::string> names;
  for (const auto& path : sculpt_paths) {
    const std::string name = fs::path(path).filename().string();
    if (!names.insert(name).second)
      throw Error(path, "another --sculpt has the same file name '" + name + "'");
    outputs.push_back((fs::path(out_dir) / name).string());
    refuse_to_overwrite(outputs.back(), inputs);
  }

  const Document source = load_sculpt_set(source_rest_path, sculpt_paths);
  const Document target = load_document(target_path);
  check_same_connectivity(*source.topology, source_rest_path, *target.topology, target_path);
  if (mask) options.mask = parse_selection_spec(*mask, target.rest);

  const Timed pre = precompute(target);
  std::vector<const Positions*> positions;
  for (const auto& s : source.sculpts) positions.push_back(&s.positions);
  double seconds = 0;
  const TransferResult result = run_timed(pre, source.rest, positions, options, seconds);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw Error(out_dir, "cannot create the output folder: " + ec.message());
  for (size_t i = 0; i < outputs.size(); ++i) write_obj_shape(target, result.sculpts[i], outputs[i]);
  print_summary(target, pre, result, options, seconds);
  std::printf("wrote %zu files to %s\n", outputs.size(), out_dir.c_str());
  return 0;
}

}  // namespace

int run_transfer(Args& args) {
  const TransferArgs a = read_args(args);
  if (a.source) return run_gltf_route(a);
  if (a.source_rest) return run_obj_route(a);
  throw UsageError("give --source (glTF route) or --source-rest (OBJ route)");
}

}  // namespace sk::cli
