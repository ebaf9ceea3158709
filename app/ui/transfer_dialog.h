// State machine of the Sculpt Transfer dialog:
//   choosing → (load + connectivity check) → ready → run → running → preview → accept → done
// with cancel during the run (back to ready), errors shown as messages in the state they happen,
// and close at any time. Loading and the transfer itself are injected so the flow is testable
// without files or the solver; the run is a BackgroundJob and poll() picks up its result.
#pragma once
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/base/background_job.h"
#include "core/mesh/document.h"
#include "core/mesh/selection.h"
#include "core/tools/transfer/transfer.h"

namespace sk::ui {

struct TransferRequest {
  std::shared_ptr<const Document> source, target;
  std::vector<int> sculpts;  // indices into source->sculpts, in order
  TransferMethod method = TransferMethod::pixar;
  VertexWeights mask;        // empty = whole mesh; else per-vertex weights on the target
};

// Reports progress in [0, 1]; returns false when the user cancelled (the runner should stop).
using TransferProgress = sk::TransferProgress;
// Returns one full-position shape per requested sculpt (same order), or throws sk::Error.
using TransferRunner =
    std::function<std::vector<Positions>(const TransferRequest&, const TransferProgress&)>;
// Loads a source: a glTF (morph targets) or an OBJ rest plus sculpt OBJs.
using SourceLoader =
    std::function<Document(const std::string& path, const std::vector<std::string>& sculpt_objs)>;
using TargetLoader = std::function<Document(const std::string& path)>;

class TransferDialog {
 public:
  enum class State { choosing, ready, running, preview, done };

  TransferDialog(SourceLoader load_source, TargetLoader load_target, TransferRunner runner);
  ~TransferDialog();  // cancels and joins a running transfer

  State state() const { return state_; }
  const std::string& message() const { return message_; }  // last error or notice

  // choosing: paths typed or picked (also drag-and-drop). The target may instead be the open
  // document (set_target_document).
  std::string source_path;
  std::vector<std::string> source_sculpt_objs;
  std::string target_path;
  void set_target_document(std::shared_ptr<const Document> target);
  // Loads both and checks connectivity; → ready on success.
  bool load();

  // ready: options.
  std::vector<bool> chosen;  // per source sculpt
  TransferMethod method = TransferMethod::pixar;
  bool use_mask = false;
  VertexWeights mask;
  const Document* source() const { return source_.get(); }
  const Document* target() const { return target_.get(); }
  void back_to_choosing();
  bool run();  // → running (needs at least one chosen sculpt)

  // running
  double progress() const { return progress_.load(); }
  void cancel_run();  // → ready once the runner returns
  void poll();        // call every frame: running → preview / ready

  // preview: step through the results.
  int step = 0;
  bool show_difference = false;
  const std::vector<Sculpt>& results() const { return results_; }
  int source_index_of_step() const;  // source sculpt shown at `step`
  void next() { if (!results_.empty()) step = (step + 1) % static_cast<int>(results_.size()); }
  void previous() { if (!results_.empty()) step = (step + static_cast<int>(results_.size()) - 1) % static_cast<int>(results_.size()); }
  // → done. Returns the target document with the transferred sculpts appended (names made unique
  // by the session that receives them).
  std::optional<std::pair<Document, std::vector<Sculpt>>> accept();
  // From any state: stops a run and closes.
  void close();

 private:
  SourceLoader load_source_;
  TargetLoader load_target_;
  TransferRunner runner_;
  State state_ = State::choosing;
  std::string message_;
  std::shared_ptr<const Document> source_, target_;
  bool target_is_open_document_ = false;

  std::atomic<double> progress_{0};
  std::vector<int> run_sculpts_;
  std::vector<Sculpt> results_;
  BackgroundJob<std::vector<Positions>> run_;  // last: joined before the members it writes go
};

}  // namespace sk::ui
