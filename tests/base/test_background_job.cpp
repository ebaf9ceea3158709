// BackgroundJob: the result or the exception reaches take(), the running callable sees cancel(),
// and the destructor (or assigning over a job) joins. Jobs block on gates the test opens, so the
// interleavings are forced, never timed.
#include "core/base/background_job.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

namespace sk {
namespace {

// Opened once by the test; a job waits on it.
struct Gate {
  std::promise<void> release;
  std::shared_future<void> opened{release.get_future().share()};
};

void wait_until(const std::atomic<bool>& flag) {
  while (!flag) std::this_thread::yield();
}

TEST(BackgroundJob, DeliversTheResult) {
  BackgroundJob<std::string> job([](const std::atomic<bool>&) { return std::string("done"); });
  EXPECT_TRUE(job.valid());
  job.wait();
  EXPECT_TRUE(job.ready());
  EXPECT_EQ(job.take(), "done");
  EXPECT_FALSE(job.valid());
  EXPECT_FALSE(job.ready());
}

TEST(BackgroundJob, DeliversAMoveOnlyResult) {
  BackgroundJob<std::unique_ptr<int>> job(
      [value = std::make_unique<int>(7)](const std::atomic<bool>&) mutable { return std::move(value); });
  const std::unique_ptr<int> result = job.take();
  ASSERT_TRUE(result);
  EXPECT_EQ(*result, 7);
}

TEST(BackgroundJob, DeliversTheExceptionToTake) {
  BackgroundJob<int> job([](const std::atomic<bool>&) -> int { throw std::runtime_error("solver failed"); });
  job.wait();
  EXPECT_TRUE(job.ready());
  try {
    job.take();
    ADD_FAILURE() << "take() returned instead of rethrowing";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "solver failed");
  }
  EXPECT_FALSE(job.valid());
}

TEST(BackgroundJob, IsNotReadyWhileTheCallableRuns) {
  Gate gate;
  std::atomic<bool> started{false};
  BackgroundJob<void> job([&](const std::atomic<bool>&) {
    started = true;
    gate.opened.wait();
  });
  wait_until(started);
  EXPECT_FALSE(job.ready());
  gate.release.set_value();
  job.wait();
  EXPECT_TRUE(job.ready());
}

TEST(BackgroundJob, WaitReturnsOnEveryWaitingThread) {
  Gate gate;
  BackgroundJob<void> job([&](const std::atomic<bool>&) { gate.opened.wait(); });
  std::atomic<int> returned{0};
  std::thread first([&] { job.wait(); ++returned; });
  std::thread second([&] { job.wait(); ++returned; });
  gate.release.set_value();
  first.join();
  second.join();
  EXPECT_EQ(returned.load(), 2);
  EXPECT_TRUE(job.ready());
}

TEST(BackgroundJob, TheRunningCallableObservesCancel) {
  std::atomic<bool> started{false};
  BackgroundJob<bool> job([&](const std::atomic<bool>& cancelled) {
    started = true;
    wait_until(cancelled);
    return cancelled.load();
  });
  wait_until(started);
  EXPECT_FALSE(job.cancel_requested());
  job.cancel();
  EXPECT_TRUE(job.cancel_requested());
  EXPECT_TRUE(job.take());  // the callable returned what it saw: the flag set
}

TEST(BackgroundJob, DestructorCancelsAndJoins) {
  std::atomic<bool> started{false}, observed_cancel{false};
  {
    BackgroundJob<void> job([&](const std::atomic<bool>& cancelled) {
      started = true;
      wait_until(cancelled);
      observed_cancel = true;
    });
    wait_until(started);
    EXPECT_FALSE(observed_cancel);
  }
  EXPECT_TRUE(observed_cancel);  // set on the job's thread before the destructor returned
}

TEST(BackgroundJob, DestructorWaitsForACallableThatIgnoresCancel) {
  std::atomic<bool> started{false}, finished{false};
  {
    BackgroundJob<void> job([&](const std::atomic<bool>&) {
      started = true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      finished = true;
    });
    wait_until(started);
  }
  EXPECT_TRUE(finished);
}

TEST(BackgroundJob, AMovedJobKeepsRunningAndDelivers) {
  Gate gate;
  BackgroundJob<int> original([&](const std::atomic<bool>&) {
    gate.opened.wait();
    return 3;
  });
  BackgroundJob<int> moved = std::move(original);
  EXPECT_FALSE(original.valid());  // a moved-from job is empty
  gate.release.set_value();
  EXPECT_EQ(moved.take(), 3);
}

TEST(BackgroundJob, AssigningOverARunningJobCancelsAndJoinsIt) {
  std::atomic<bool> started{false}, observed_cancel{false};
  BackgroundJob<int> job([&](const std::atomic<bool>& cancelled) {
    started = true;
    wait_until(cancelled);
    observed_cancel = true;
    return 1;
  });
  wait_until(started);
  job = BackgroundJob<int>([](const std::atomic<bool>&) { return 2; });
  EXPECT_TRUE(observed_cancel);
  EXPECT_EQ(job.take(), 2);
}

}  // namespace
}  // namespace sk
