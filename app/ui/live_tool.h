// The Bandage / Relax tool session: one solver per document, a LiveWorker that runs the newest
// request, and the preview result the viewport shows until Apply or Esc.
//
// Rest-only work (the Bandage energy matrix, the Relax rest weights) is document-load work: it
// starts on a background thread in set_document(), so the first key press only pays for what
// depends on the selection. A request made before it finishes waits for it on the worker thread,
// never on the caller's. Solvers are rebuilt on the worker only when the options need another one.
#pragma once
#include <atomic>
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

// What the status bar shows about the tool: what the last dab cost and whether the document's
// background precomputation is still running.
struct LiveStatus {
  ToolKind kind = ToolKind::none;                  // tool of the last result
  DirichletUpdate update = DirichletUpdate::none;  // Bandage: how the factor followed the dab
  int vertices = 0;        // Bandage: free vertices; Relax: moving vertices
  int region_vertices = 0; // Bandage: rows of the factored system
  double solve_ms = 0;     // worker wall time of the last result (the dab's cost)
  double factor_ms = 0;    // Bandage: of which the factor change (refactor or row updates)
  bool precomputing = false;  // rest-only solver setup of the document still running
  // One line, e.g. "Bandage: 9.4 ms (update, 3836 free of 4410 factored)", with ", preparing
  // solvers" appended (or alone: "preparing solvers in the background") while precomputing.
  std::string text() const;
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
  // The last result's cost and the background precomputation state (cheap, call every frame).
  LiveStatus status() const;
  // True while set_document()'s rest-only precomputation runs.
  bool precomputing() const;
  // Blocks until that precomputation is done (benchmarks and tests time the first press after it).
  void wait_precomputed() const;
  // Esc: stops solving and drops the preview. Apply: the caller takes preview() first.
  void cancel();
  // Blocks until the queued solve is done (Apply waits so it commits the newest result).
  void wait();

 private:
  struct Solvers;
  // Runs one request on the worker thread: the solve, its note and its status.
  static Positions run_request(Solvers& s, ToolKind kind, const Positions& shape,
                               const VertexWeights& selection, const ToolSettings& settings);
  std::shared_ptr<Solvers> solvers_;
  std::shared_ptr<const Positions> shape_;  // the last requested shape (shared by its jobs)
  LiveWorker worker_;
  ToolKind kind_ = ToolKind::none;
  std::optional<Positions> preview_;
  double last_solve_ms_ = 0;
  std::string last_error_, last_note_;
  LiveStatus status_;
};

}  // namespace sk::ui
