// sculptkit-cli transfer: refit a source character's sculpts onto a target character.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <functional>
#include <optional>
#include <set>

#include "app/cli/commands.h"
#include "app/common/transfer_report.h"
#include "core/base/error.h"
#include "core/io/io.h"
#include "core/io/usd_bridge.h"
#include "core/mesh/selection.h"
#include "app/cli/shape_output.h"
#include "app/cli/tool_options.h"
#include "app/cli/transfer_blocks.h"
#include "core/tools/transfer/transfer.h"

namespace sk::cli {

const char* const kTransferUsage =
    "usage:\n"
    "  sculptkit-cli transfer --source SRC.gltf --target TGT.gltf -o OUT.gltf\n"
    "                         [--method pixar|sp04] [--only NAME,NAME] [--mask SPEC] [--anchor-static]\n"
    "  sculptkit-cli transfer --source SRC.gltf --target A.glb [--target B.glb ...] --out-dir DIR\n"
    "                         [--report FILE.csv|FILE.json] [--skip-existing] [options as above]\n"
    "  sculptkit-cli transfer --source-rest SRC_REST.obj --sculpt POSE.obj [--sculpt POSE2.obj ...]\n"
    "                         --target-rest TGT_REST.obj|FOLDER [--target-rest ...] --out-dir DIR\n"
    "                         [--method pixar|sp04] [--mask SPEC] [--anchor-static]\n"
    "                         [--report FILE.csv|FILE.json] [--skip-existing]\n"
    "\n"
    "Refits the source's sculpts onto the target (same connectivity, any shape and orientation).\n"
    "glTF route: the source's morph targets (or those named by --only) are transferred and written\n"
    "as the target's morph targets with the same names (replacing same-named ones) to OUT.\n"
    "OBJ route: each sculpt is written as DIR/<sculpt file name> in the target's vertex order,\n"
    "with the target's faces, UVs and groups.\n"
    "\n"
    "Batch: every target is factored once. glTF route: DIR/<target file name>. OBJ route with\n"
    "several targets (or a FOLDER of .obj rests): DIR/<target name>/<sculpt file name>. A target\n"
    "that fails (bad file, other connectivity) is reported and the others are still written; the\n"
    "exit code is then 1.\n"
    "  --report FILE    one row per (target, shape): max and RMS displacement from the target\n"
    "                   rest, degenerate faces, held vertices, seconds; .csv holds only the\n"
    "                   rows, .json the rows and the summary\n"
    "  --skip-existing  leave targets whose outputs all exist untouched (resumes a batch)\n"
    "\n"
    "  --mask SPEC      blend with the target rest: all | sphere:x,y,z,r | file:PATH (weights\n"
    "                   0–1, in target coordinates)\n"
    "\n"
    "Per connected part: vertices the sculpt leaves in place stay exactly at the target rest (parts\n"
    "it does not touch are copied bit for bit); a part it moves entirely moves by the rotated\n"
    "displacement; --anchor-static instead uses one factorization for every sculpt, and those\n"
    "vertices only fix the part's translation (faster on big batches).\n"
    "Transfer settings:\n";

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

bool has_gltf_extension(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".gltf" || ext == ".glb" || is_usd_path(path);  // documents with sculpts
}

// Every option of both routes, read up front so the route can follow from what was given.
struct TransferArgs {
  std::optional<std::string> source, output, only;          // glTF route
  std::vector<std::string> targets;
  std::optional<std::string> source_rest, out_dir;          // OBJ route (and glTF batches)
  std::vector<std::string> target_rests, sculpts;
  std::optional<std::string> mask, report;
  bool skip_existing = false;
  TransferOptions options;
};

TransferArgs read_args(Args& args) {
  TransferArgs a;
  a.source = args.value("--source");
  a.targets = args.values("--target");
  a.output = args.value("-o");
  a.only = args.value("--only");
  a.source_rest = args.value("--source-rest");
  a.target_rests = args.values("--target-rest");
  a.out_dir = args.value("--out-dir");
  a.sculpts = args.values("--sculpt");
  a.mask = args.value("--mask");
  a.report = args.value("--report");
  a.skip_existing = args.flag("--skip-existing");
  // A bad method is bad input (exit 1) here, as it always was.
  const Setting& method = transfer_settings::method;
  a.options.method = parse_transfer_method(
      args.value(method.option).value_or(setting_default_text(method)), method.option);
  a.options.hold_static_vertices = setting_option(args, transfer_settings::hold_static_vertices) != 0;
  args.finish();
  if (a.report && lower_extension(*a.report) != ".csv" && lower_extension(*a.report) != ".json")
    throw UsageError("--report must name a .csv or .json file");
  return a;
}

std::string need(const std::optional<std::string>& value, const char* name) {
  if (!value) throw UsageError(std::string("missing ") + name);
  return *value;
}

// One target of a batch: its input and the files it writes.
struct TargetJob {
  std::string path;
  std::vector<std::string> outputs;
};

// Progress on stderr: on a terminal one line rewritten in place (shapes done, rate, time left);
// otherwise one plain line per finished target. Single-target runs print only the terminal line.
class BatchProgress {
 public:
  BatchProgress(int total_shapes, bool batch)
      : total_(total_shapes), batch_(batch), terminal_(::isatty(STDERR_FILENO)) {}

  TransferProgress for_target(int shapes) {
    if (!terminal_) return {};
    return [this, shapes](double fraction) {
      const double done = done_ + fraction * shapes, elapsed = seconds_since(start_);
      const double rate = elapsed > 0 ? done / elapsed : 0;
      std::fprintf(stderr, "\rtransfer: %d/%d shapes, %.1f shapes/s, %.0f s left   ", int(done), total_,
                   rate, rate > 0 ? (total_ - done) / rate : 0.0);
      std::fflush(stderr);
      return true;
    };
  }

  void finished(const std::string& target, int shapes, const std::string& status) {
    done_ += shapes;
    if (terminal_) std::fputs("\r\033[K", stderr);
    if (batch_) std::fprintf(stderr, "transfer: %s: %s\n", target.c_str(), status.c_str());
    std::fflush(stderr);
  }

 private:
  int total_, done_ = 0;
  bool batch_, terminal_;
  Clock::time_point start_ = Clock::now();
};

// Transfers the source's `shape_names.size()` sculpts onto one target document: factor, solve
// (transfer_in_blocks: each result goes to `take` as soon as its block is solved), one report row
// per sculpt. Output: how many sculpts were transferred.
int transfer_onto(const Document& target, const Positions& source_rest, const SourceSculpt& source_sculpt,
                  const std::vector<std::string>& shape_names, TransferOptions options,
                  const std::optional<std::string>& mask, BatchProgress& progress, BatchRecord& record,
                  const TakeSculpt& take) {
  if (mask) options.mask = parse_selection_spec(*mask, target.rest);
  const auto start = Clock::now();
  const TransferTarget pre = precompute_transfer_target(target.topology, target.rest, target.path);
  const double factor_seconds = seconds_since(start);
  const int count = static_cast<int>(shape_names.size());
  const size_t first_row = record.rows.size();
  double seconds = 0;
  const TransferResult result = transfer_in_blocks(pre, source_rest, count, options, source_sculpt,
                                                   [&](int k, Positions sculpt) {
    ReportRow row = measure_report_row(sculpt, target.rest);
    row.target = target.path;
    row.shape = shape_names[k];
    record.rows.push_back(std::move(row));
    take(k, std::move(sculpt));
  }, seconds, progress.for_target(count));
  const size_t transferred = record.rows.size() - first_row;
  for (size_t i = first_row; i < record.rows.size(); ++i) {
    ReportRow& row = record.rows[i];
    row.degenerate_target_faces = result.degenerate_target_faces;
    row.degenerate_source_faces = result.degenerate_source_faces;
    row.factor_seconds = factor_seconds;
    row.seconds = seconds / double(transferred);
  }
  std::printf("transferred %zu sculpts (%s) onto %s: %d vertices, %d faces, %d parts\n",
              transferred, transfer_method_name(options.method), target.path.c_str(),
              target.num_vertices(), target.topology->num_faces(), pre.num_components());
  std::printf("degenerate faces: %d in the target (weight 0), %d in the source (neighbour transform)\n",
              result.degenerate_target_faces, result.degenerate_source_faces);
  std::printf("time: factor %.3f s, transfer %.3f s\n", factor_seconds, seconds);
  return static_cast<int>(transferred);
}

// Runs `transfer_one` for every job: a job whose outputs all exist is skipped with
// --skip-existing; with several jobs a failing one is reported and the others still run. Prints
// the summary, writes the report; exit code 1 if any target failed.
int run_jobs(const std::vector<TargetJob>& jobs, const TransferArgs& a, int shapes_per_target,
             const std::function<int(const TargetJob&, BatchProgress&, BatchRecord&)>& transfer_one) {
  const auto start = Clock::now();
  BatchRecord record;
  record.targets = static_cast<int>(jobs.size());
  BatchProgress progress(shapes_per_target * record.targets, jobs.size() > 1);
  for (const TargetJob& job : jobs) {
    const bool done = std::all_of(job.outputs.begin(), job.outputs.end(),
                                  [](const std::string& p) { return fs::exists(p); });
    if (a.skip_existing && done) {
      ++record.skipped;
      progress.finished(job.path, shapes_per_target, "skipped (outputs exist)");
      continue;
    }
    if (jobs.size() == 1) {
      record.shapes += transfer_one(job, progress, record);
      progress.finished(job.path, shapes_per_target, "done");
      continue;
    }
    try {
      record.shapes += transfer_one(job, progress, record);
      progress.finished(job.path, shapes_per_target, "done");
    } catch (const Error& e) {
      ++record.failed;
      progress.finished(job.path, shapes_per_target, "failed");
      std::fprintf(stderr, "sculptkit-cli: error: %s\n", e.what());
    }
  }
  record.seconds = seconds_since(start);
  if (jobs.size() > 1 || a.report) std::printf("summary: %s\n", summary_line(record).c_str());
  if (a.report) write_report(*a.report, record);
  if (record.failed == 0) return 0;
  std::fprintf(stderr, "sculptkit-cli: error: %d of %d targets failed\n", record.failed, record.targets);
  return 1;
}

// The output of every target, refusing duplicates and outputs that would overwrite an input.
void check_outputs(const std::vector<TargetJob>& jobs, const std::vector<std::string>& inputs) {
  std::set<std::string> seen;
  for (const TargetJob& job : jobs)
    for (const std::string& out : job.outputs) {
      if (!seen.insert(fs::path(out).lexically_normal().string()).second)
        throw Error(job.path, "another target writes the same output '" + out + "'");
      refuse_to_overwrite(out, inputs);
    }
}

void create_folder_of(const std::string& file) {
  const fs::path dir = fs::path(file).parent_path();
  std::error_code ec;
  if (!dir.empty()) fs::create_directories(dir, ec);
  if (ec) throw Error(dir.string(), "cannot create the output folder: " + ec.message());
}

int run_gltf_route(const TransferArgs& a) {
  const std::string source_path = need(a.source, "--source");
  if (a.targets.empty()) throw UsageError("missing --target");
  if (a.source_rest || !a.target_rests.empty() || !a.sculpts.empty())
    throw UsageError("--source/--target cannot be mixed with the OBJ route's options");
  if (a.output && (a.out_dir || a.targets.size() > 1))
    throw UsageError("-o takes a single --target; use --out-dir for several");
  std::vector<TargetJob> jobs;
  if (a.output) {
    if (!has_gltf_extension(*a.output))
      throw UsageError("-o must name a .gltf, .glb or USD file (use the OBJ route with --out-dir for OBJ)");
    jobs.push_back({a.targets[0], {*a.output}});
  } else {
    const std::string out_dir = need(a.out_dir, "-o or --out-dir");
    for (const auto& t : a.targets) jobs.push_back({t, {(fs::path(out_dir) / fs::path(t).filename()).string()}});
  }
  std::vector<std::string> inputs = a.targets;
  inputs.push_back(source_path);
  check_outputs(jobs, inputs);

  Document source = load_document(source_path);
  source.gltf.reset();  // the source is only read: its file's scene, kept for a write, can go
  std::vector<int> chosen;
  if (a.only) {
    for (const auto& name : split_list(*a.only)) {
      const int index = source.find_sculpt(name);
      if (index < 0) throw Error(source_path, "has no sculpt named '" + name + "'");
      chosen.push_back(index);
    }
  } else {
    for (size_t s = 0; s < source.sculpts.size(); ++s) chosen.push_back(static_cast<int>(s));
  }
  if (chosen.empty()) throw Error(source_path, "has no sculpts (morph targets) to transfer");
  std::vector<std::string> names;
  for (int s : chosen) names.push_back(source.sculpts[s].name);
  const SourceSculpt source_sculpt = [&](int k) { return source.sculpt_positions(chosen[k]); };

  return run_jobs(jobs, a, static_cast<int>(chosen.size()),
                  [&](const TargetJob& job, BatchProgress& progress, BatchRecord& record) {
    Document target = load_document(job.path);
    check_same_connectivity(*source.topology, source_path, *target.topology, job.path);
    // Each result is stored as the target's sculpt (its moved rows only) as soon as it is solved.
    const int transferred = transfer_onto(target, source.rest, source_sculpt, names, a.options, a.mask, progress,
                                          record, [&](int k, Positions sculpt) {
      const int existing = target.find_sculpt(names[k]);
      if (existing >= 0) target.set_sculpt_positions(existing, sculpt);
      else target.add_sculpt(names[k], sculpt);
    });
    const std::string& output = job.outputs[0];
    create_folder_of(output);
    save_and_warn(target, output);
    std::printf("wrote %s\n", output.c_str());
    return transferred;
  });
}

// --target-rest values, each a file or a folder whose .obj files are taken in name order.
std::vector<std::string> expand_target_rests(const std::vector<std::string>& values) {
  std::vector<std::string> paths;
  for (const auto& value : values) {
    std::error_code ec;
    if (!fs::is_directory(value, ec)) {
      paths.push_back(value);
      continue;
    }
    std::vector<std::string> found;
    for (fs::directory_iterator it(value, ec), end; !ec && it != end; it.increment(ec))
      if (it->is_regular_file() && lower_extension(it->path().string()) == ".obj")
        found.push_back(it->path().string());
    if (ec) throw Error(value, "cannot list the folder: " + ec.message());
    if (found.empty()) throw Error(value, "folder holds no .obj target rests");
    std::sort(found.begin(), found.end());
    paths.insert(paths.end(), found.begin(), found.end());
  }
  return paths;
}

int run_obj_route(const TransferArgs& a) {
  const std::string source_rest_path = need(a.source_rest, "--source-rest");
  const std::vector<std::string>& sculpt_paths = a.sculpts;
  if (a.target_rests.empty()) throw UsageError("missing --target-rest");
  const std::string out_dir = need(a.out_dir, "--out-dir");
  if (!a.targets.empty() || a.output || a.only)
    throw UsageError("--source-rest/--sculpt/--target-rest/--out-dir cannot be mixed with the glTF route's options");
  if (sculpt_paths.empty()) throw UsageError("give at least one --sculpt");
  const std::vector<std::string> target_paths = expand_target_rests(a.target_rests);

  std::vector<std::string> names;
  std::set<std::string> unique_names;
  for (const auto& path : sculpt_paths) {
    names.push_back(fs::path(path).filename().string());
    if (!unique_names.insert(names.back()).second)
      throw Error(path, "another --sculpt has the same file name '" + names.back() + "'");
  }
  // One target: DIR/<sculpt>; several: DIR/<target name>/<sculpt>.
  std::vector<TargetJob> jobs;
  for (const auto& target : target_paths) {
    const fs::path dir = target_paths.size() == 1 ? fs::path(out_dir) : fs::path(out_dir) / fs::path(target).stem();
    TargetJob job{target, {}};
    for (const auto& name : names) job.outputs.push_back((dir / name).string());
    jobs.push_back(std::move(job));
  }
  std::vector<std::string> inputs = sculpt_paths;
  inputs.push_back(source_rest_path);
  inputs.insert(inputs.end(), target_paths.begin(), target_paths.end());
  check_outputs(jobs, inputs);

  const Document source = load_sculpt_set(source_rest_path, sculpt_paths);
  const SourceSculpt source_sculpt = [&](int k) { return source.sculpt_positions(k); };

  return run_jobs(jobs, a, static_cast<int>(names.size()),
                  [&](const TargetJob& job, BatchProgress& progress, BatchRecord& record) {
    const Document target = load_document(job.path);
    check_same_connectivity(*source.topology, source_rest_path, *target.topology, job.path);
    std::vector<Positions> results;
    const int transferred = transfer_onto(target, source.rest, source_sculpt, names, a.options, a.mask, progress,
                                          record, [&](int, Positions sculpt) { results.push_back(std::move(sculpt)); });
    create_folder_of(job.outputs[0]);
    const fs::path dir = fs::path(job.outputs[0]).parent_path();
    for (size_t i = 0; i < job.outputs.size(); ++i) write_obj_shape(target, results[i], job.outputs[i]);
    std::printf("wrote %zu files to %s\n", job.outputs.size(), dir.string().c_str());
    return transferred;
  });
}

}  // namespace

int run_transfer(Args& args) {
  const TransferArgs a = read_args(args);
  if (a.source) return run_gltf_route(a);
  if (a.source_rest) return run_obj_route(a);
  throw UsageError("give --source (glTF route) or --source-rest (OBJ route)");
}

}  // namespace sk::cli
