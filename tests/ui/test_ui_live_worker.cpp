// LiveWorker: newest request wins, results never out of order, cancel discards.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <thread>

#include "app/ui/live_worker.h"

namespace {

using sk::ui::LiveWorker;

sk::Positions tagged(double tag) {
  sk::Positions p(1, 3);
  p << tag, 0, 0;
  return p;
}

// A job that blocks until released, so the test controls the interleaving without timing.
struct Gate {
  std::promise<void> release;
  std::shared_future<void> opened{release.get_future().share()};
  std::atomic<bool> started{false};
};

TEST(UiLiveWorker, NewestPendingRequestWinsAndOlderAreSkipped) {
  LiveWorker worker;
  Gate gate;
  std::atomic<int> runs{0};
  worker.submit([&](const std::atomic<bool>&) {
    gate.started = true;
    gate.opened.wait();
    ++runs;
    return tagged(1);
  });
  while (!gate.started) std::this_thread::yield();
  // While job 1 runs, three more arrive: only the last may run.
  for (int k = 2; k <= 4; ++k)
    worker.submit([&, k](const std::atomic<bool>&) {
      ++runs;
      return tagged(k);
    });
  gate.release.set_value();
  worker.wait_idle();
  EXPECT_EQ(runs.load(), 2);
  auto result = worker.take_result();
  ASSERT_TRUE(result);
  EXPECT_EQ(result->generation, 4u);
  EXPECT_EQ(result->positions(0, 0), 4.0);
  EXPECT_FALSE(worker.take_result());  // taken once
}

TEST(UiLiveWorker, ResultsComeInIncreasingGenerationOrder) {
  LiveWorker worker;
  std::uint64_t last = 0;
  int seen = 0;
  for (int k = 1; k <= 50; ++k) {
    worker.submit([k](const std::atomic<bool>&) { return tagged(k); });
    if (auto r = worker.take_result()) {
      EXPECT_GT(r->generation, last);
      EXPECT_EQ(r->positions(0, 0), static_cast<double>(r->generation));
      last = r->generation;
      ++seen;
    }
  }
  worker.wait_idle();
  auto final_result = worker.take_result();
  if (final_result) {
    EXPECT_GT(final_result->generation, last);
    last = final_result->generation;
  }
  EXPECT_EQ(last, 50u);  // the newest request always finishes
}

TEST(UiLiveWorker, CancelStopsRunningJobAndDiscardsItsResult) {
  LiveWorker worker;
  std::atomic<bool> started{false}, saw_cancel{false};
  worker.submit([&](const std::atomic<bool>& cancelled) {
    started = true;
    while (!cancelled) std::this_thread::yield();
    saw_cancel = true;
    return tagged(1);
  });
  while (!started) std::this_thread::yield();
  worker.submit([](const std::atomic<bool>&) { return tagged(2); });  // pending, to be dropped
  worker.cancel();
  worker.wait_idle();
  EXPECT_TRUE(saw_cancel);
  EXPECT_FALSE(worker.take_result());
  // The worker is still usable after a cancel.
  worker.submit([](const std::atomic<bool>&) { return tagged(3); });
  worker.wait_idle();
  auto r = worker.take_result();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->positions(0, 0), 3.0);
}

TEST(UiLiveWorker, JobErrorsAreReportedNotThrown) {
  LiveWorker worker;
  worker.submit([](const std::atomic<bool>&) -> sk::Positions {
    throw std::runtime_error("solver failed");
  });
  worker.wait_idle();
  auto r = worker.take_result();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->error, "solver failed");
  EXPECT_EQ(r->positions.rows(), 0);
}

TEST(UiLiveWorker, DestructorStopsALongJob) {
  std::atomic<bool> started{false}, observed_cancel{false};
  {
    LiveWorker worker;
    worker.submit([&](const std::atomic<bool>& cancelled) {
      started = true;
      while (!cancelled) std::this_thread::yield();
      observed_cancel = cancelled.load();
      return tagged(0);
    });
    while (!started) std::this_thread::yield();
    EXPECT_FALSE(observed_cancel);  // still running: only the destructor cancels it
  }  // the destructor sets the job's cancel flag and joins the worker
  EXPECT_TRUE(observed_cancel);
}

}  // namespace
