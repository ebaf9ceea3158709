// The Bandage / Relax tool session: one solver per document (built lazily on the worker thread,
// reused while topology and rest are unchanged — the solvers' cache keys), a LiveWorker that runs
// the newest request, and the preview result the viewport shows until Apply or Esc.
#pragma once
#include <memory>
#include <optional>
#include <string>

#include "core/tools/bandage/bandage.h"
#include "app/ui/live_worker.h"
#include "core/tools/relax/relax.h"

namespace sk::ui {

enum class ToolKind { none, bandage, relax };
const char* tool_name(ToolKind kind);

struct ToolSettings {
  BandageOptions bandage;
  RelaxOptions relax;
  bool live = true;  // re-solve after every dab
};

class LiveTool {
 public:
  LiveTool();
  ~LiveTool();
  // New document: drops the solvers (they are built for one topology + rest).
  void set_document(TopologyPtr topology, const Positions& rest);

  // Starts (or continues) `kind` and queues a solve of `shape` with `selection`.
  void request(ToolKind kind, const Positions& shape, const VertexWeights& selection,
               const ToolSettings& settings);
  // Call every frame: takes the newest finished result into preview(). True when it changed.
  bool poll();
  ToolKind kind() const { return kind_; }
  bool busy() const { return worker_.busy(); }
  const std::optional<Positions>& preview() const { return preview_; }
  double last_solve_ms() const { return last_solve_ms_; }
  const std::string& last_error() const { return last_error_; }
  const std::string& last_note() const { return last_note_; }
  // Esc: stops solving and drops the preview. Apply: the caller takes preview() first.
  void cancel();
  // Blocks until the queued solve is done (Apply waits so it commits the newest result).
  void wait();

 private:
  struct Solvers;
  std::shared_ptr<Solvers> solvers_;
  LiveWorker worker_;
  ToolKind kind_ = ToolKind::none;
  std::optional<Positions> preview_;
  double last_solve_ms_ = 0;
  std::string last_error_, last_note_;
};

}  // namespace sk::ui
