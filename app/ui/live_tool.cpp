#include "app/ui/live_tool.h"

#include <chrono>
#include <cstdio>
#include <mutex>

#include "core/base/background_job.h"
#include "core/tools/solver_cache.h"

namespace sk::ui {

const char* tool_name(ToolKind kind) {
  switch (kind) {
    case ToolKind::bandage: return "Bandage";
    case ToolKind::relax: return "Relax";
    case ToolKind::none: break;
  }
  return "Select";
}

std::string LiveStatus::text() const {
  char line[160] = "";
  if (kind == ToolKind::bandage)
    std::snprintf(line, sizeof line, "Bandage: %.1f ms (%s, %d free of %d factored)", solve_ms,
                  dirichlet_update_name(update), vertices, region_vertices);
  else if (kind == ToolKind::relax)
    std::snprintf(line, sizeof line, "Relax: %.1f ms (%d moving)", solve_ms, vertices);
  std::string out = line;
  if (precomputing) out += out.empty() ? "preparing solvers in the background" : ", preparing solvers";
  return out;
}

// The solvers of one document. The precomputation job fills them before the worker may touch
// them (each request waits for `precomputed` first); after that only the worker, one request at a
// time.
struct LiveTool::Solvers {
  TopologyPtr topology;
  Positions rest;
  // Keyed on the topology, though one Solvers serves one document: Relax's rest weights depend
  // on no setting, Bandage's energy on its precompute settings.
  SolverCache<BandageSolver> bandage{kBandageSettings};
  SolverCache<Relaxer> relaxer{{}};
  std::mutex note_mutex;  // note and status: written by the worker, read by poll()
  std::string note;
  LiveStatus status;
  // Last member: destroyed first, it stops and joins the precomputation before the others go.
  BackgroundJob<void> precomputed;

  // Rest-only setup with the default options (a failure leaves the solver to the first request,
  // which reports the error).
  void precompute(const std::atomic<bool>& stop) {
    try {
      bandage_solver(BandageOptions{});
    } catch (const std::exception&) {
      bandage.reset();
    }
    if (stop) return;
    try {
      relax_solver();
    } catch (const std::exception&) {
      relaxer.reset();
    }
  }
  BandageSolver& bandage_solver(const BandageOptions& options) {
    return bandage.get(topology.get(), setting_values(options),
                       [&] { return std::make_unique<BandageSolver>(topology, rest, options); });
  }
  Relaxer& relax_solver() {
    return relaxer.get(topology.get(), {}, [&] { return std::make_unique<Relaxer>(topology, rest); });
  }
};

LiveTool::LiveTool() = default;
LiveTool::~LiveTool() { worker_.cancel(); }

void LiveTool::set_document(TopologyPtr topology, const Positions& rest) {
  cancel();
  worker_.wait_idle();
  solvers_ = std::make_shared<Solvers>();
  solvers_->topology = std::move(topology);
  solvers_->rest = rest;
  shape_.reset();
  Solvers* raw = solvers_.get();  // the job is joined in ~Solvers, so raw outlives it
  solvers_->precomputed =
      BackgroundJob<void>([raw](const std::atomic<bool>& stop) { raw->precompute(stop); });
}

Positions LiveTool::run_request(Solvers& s, ToolKind kind, const Positions& shape,
                      const VertexWeights& selection, const ToolSettings& settings) {
  s.precomputed.wait();
  LiveStatus status;
  status.kind = kind;
  std::string note;
  Positions out;
  const auto start = std::chrono::steady_clock::now();
  if (kind == ToolKind::bandage) {
    // One Solvers per document (set_document), so only the options can differ: no per-dab
    // comparison of the whole rest shape.
    BandageSolver& bandage = s.bandage_solver(settings.bandage);
    bandage.set_keep_volume(settings.bandage.keep_volume);
    BandageStats stats;
    out = bandage.solve(shape, selection, &stats);
    note = stats.message.empty() ? std::string(dirichlet_update_name(stats.update)) + ", " +
                                       std::to_string(stats.free_vertices) + " free"
                                 : stats.message;
    status.update = stats.update;
    status.vertices = stats.free_vertices;
    status.region_vertices = stats.region_vertices;
    status.factor_ms = stats.factor_ms;
  } else {
    RelaxStats stats;
    out = s.relax_solver().relax(shape, selection, settings.relax, &stats);
    note = std::to_string(stats.moving_vertices) + " moving";
    status.vertices = stats.moving_vertices;
  }
  status.solve_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::lock_guard lock(s.note_mutex);
  s.note = note;
  s.status = status;
  return out;
}

void LiveTool::request(ToolKind kind, const Positions& shape, const VertexWeights& selection,
                       const ToolSettings& settings) {
  if (!solvers_ || kind == ToolKind::none) return;
  kind_ = kind;
  // While painting only the selection changes: the shape snapshot is shared, not copied per dab.
  if (!shape_ || shape_->rows() != shape.rows() || *shape_ != shape)
    shape_ = std::make_shared<const Positions>(shape);
  auto solvers = solvers_;
  worker_.submit([solvers, kind, shape = shape_, selection, settings](const std::atomic<bool>&) {
    return run_request(*solvers, kind, *shape, selection, settings);
  });
}

bool LiveTool::poll() {
  auto result = worker_.take_result();
  if (!result || kind_ == ToolKind::none) return false;
  last_solve_ms_ = result->solve_ms;
  if (!result->error.empty()) {
    last_error_ = result->error;
    return false;
  }
  last_error_.clear();
  {
    std::lock_guard lock(solvers_->note_mutex);
    last_note_ = solvers_->note;
    status_ = solvers_->status;
  }
  status_.solve_ms = result->solve_ms;
  preview_ = std::move(result->positions);
  return true;
}

LiveStatus LiveTool::status() const {
  LiveStatus s = status_;
  s.precomputing = precomputing();
  return s;
}

bool LiveTool::precomputing() const {
  return solvers_ && solvers_->precomputed.valid() && !solvers_->precomputed.ready();
}

void LiveTool::wait_precomputed() const {
  if (solvers_) solvers_->precomputed.wait();
}

void LiveTool::cancel() {
  worker_.cancel();
  preview_.reset();
  kind_ = ToolKind::none;
  last_error_.clear();
  status_ = LiveStatus{};
}

void LiveTool::wait() { worker_.wait_idle(); }

}  // namespace sk::ui
