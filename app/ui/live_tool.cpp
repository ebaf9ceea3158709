#include "app/ui/live_tool.h"

#include <mutex>

namespace sk::ui {

const char* tool_name(ToolKind kind) {
  switch (kind) {
    case ToolKind::bandage: return "Bandage";
    case ToolKind::relax: return "Relax";
    case ToolKind::none: break;
  }
  return "Select";
}

// Solvers are touched only by the worker thread (one job at a time), so they need no lock.
struct LiveTool::Solvers {
  TopologyPtr topology;
  Positions rest;
  std::unique_ptr<BandageSolver> bandage;
  std::unique_ptr<Relaxer> relaxer;
  std::mutex note_mutex;
  std::string note;
};

LiveTool::LiveTool() = default;
LiveTool::~LiveTool() { worker_.cancel(); }

void LiveTool::set_document(TopologyPtr topology, const Positions& rest) {
  cancel();
  worker_.wait_idle();
  solvers_ = std::make_shared<Solvers>();
  solvers_->topology = std::move(topology);
  solvers_->rest = rest;
}

void LiveTool::request(ToolKind kind, const Positions& shape, const VertexWeights& selection,
                       const ToolSettings& settings) {
  if (!solvers_ || kind == ToolKind::none) return;
  kind_ = kind;
  auto solvers = solvers_;
  worker_.submit([solvers, kind, shape, selection, settings](const std::atomic<bool>&) {
    Solvers& s = *solvers;
    std::string note;
    Positions out;
    if (kind == ToolKind::bandage) {
      // One Solvers per document (set_document), so only the options can differ: no per-dab
      // comparison of the whole rest shape.
      if (!s.bandage || !s.bandage->same_energy(settings.bandage))
        s.bandage = std::make_unique<BandageSolver>(s.topology, s.rest, settings.bandage);
      s.bandage->set_keep_volume(settings.bandage.keep_volume);
      BandageStats stats;
      out = s.bandage->solve(shape, selection, &stats);
      note = stats.message.empty()
                 ? std::string(dirichlet_update_name(stats.update)) + ", " +
                       std::to_string(stats.free_vertices) + " free"
                 : stats.message;
    } else {
      if (!s.relaxer) s.relaxer = std::make_unique<Relaxer>(s.topology, s.rest);
      RelaxStats stats;
      out = s.relaxer->relax(shape, selection, settings.relax, &stats);
      note = std::to_string(stats.moving_vertices) + " moving";
    }
    std::lock_guard lock(s.note_mutex);
    s.note = note;
    return out;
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
  }
  preview_ = std::move(result->positions);
  return true;
}

void LiveTool::cancel() {
  worker_.cancel();
  preview_.reset();
  kind_ = ToolKind::none;
  last_error_.clear();
}

void LiveTool::wait() { worker_.wait_idle(); }

}  // namespace sk::ui
