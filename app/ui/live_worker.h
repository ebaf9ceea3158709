// Background solver for live mode: the brush submits a new solve after every dab; the worker
// always runs the NEWEST request (older pending ones are dropped), and the viewport takes the
// newest finished result without ever waiting. Results are handed out in increasing generation
// order only, and cancel() discards everything submitted before it.
//
// The worker is one BackgroundJob that serves requests for the worker's lifetime, so a dab's
// solve starts as soon as the previous one ends, on a thread that is already running.
#pragma once
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "core/base/background_job.h"
#include "core/mesh/mesh.h"

namespace sk::ui {

// A solve: reads its own copies of the inputs, may poll `cancelled` to stop early.
using LiveJob = std::function<Positions(const std::atomic<bool>& cancelled)>;

struct LiveResult {
  std::uint64_t generation = 0;  // submit() number of the request this answers
  Positions positions;
  double solve_ms = 0;           // wall time of the job
  std::string error;             // non-empty when the job threw (positions then empty)
};

class LiveWorker {
 public:
  LiveWorker();
  ~LiveWorker();  // cancels and joins
  LiveWorker(const LiveWorker&) = delete;
  LiveWorker& operator=(const LiveWorker&) = delete;

  // Queues a job, replacing any job not yet started. Returns its generation (1, 2, …).
  std::uint64_t submit(LiveJob job);
  // The newest finished result newer than the last one taken, or nothing. Never blocks on a job.
  std::optional<LiveResult> take_result();
  // Drops the pending job, asks the running one to stop and discards all results so far.
  void cancel();
  // Blocks until no job is pending or running (tests and Apply use it).
  void wait_idle();
  bool busy() const;

 private:
  // The serving loop: runs requests until `stopping` is set (under mutex_, by the destructor).
  void serve(const std::atomic<bool>& stopping);

  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  LiveJob pending_;
  std::uint64_t pending_generation_ = 0;
  std::uint64_t next_generation_ = 1;
  std::uint64_t running_generation_ = 0;  // 0 = idle
  std::uint64_t discard_up_to_ = 0;       // results with generation ≤ this are dropped
  std::uint64_t last_taken_ = 0;
  std::optional<LiveResult> finished_;
  std::atomic<bool> cancel_running_{false};
  BackgroundJob<void> serving_;  // last: it starts after every other member is initialised
};

}  // namespace sk::ui
