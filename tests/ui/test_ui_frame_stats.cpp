// FrameStats without a window: the loop sleeps only after kSettleFrames quiet frames, frame work
// and intervals skip the frame after a sleep, the live latency runs from request to result, and
// an open's log line comes once, with the first frame presented after it.
#include <gtest/gtest.h>

#include "app/ui/frame_stats.h"

namespace {

using sk::ui::FrameStats;
using namespace std::chrono_literals;

TEST(UiFrameStats, SleepsOnlyAfterTheSettleFrames) {
  FrameStats stats;
  for (int k = 0; k < FrameStats::kSettleFrames; ++k) EXPECT_FALSE(stats.settle(false));
  EXPECT_TRUE(stats.settle(false));
  stats.on_input();
  EXPECT_FALSE(stats.settle(false));  // input wakes it
  for (int k = 0; k < 2 * FrameStats::kSettleFrames; ++k) EXPECT_FALSE(stats.settle(true));  // working
}

TEST(UiFrameStats, SummarisesWorkIntervalsAndLatency) {
  const FrameStats::Clock::time_point t0{};
  FrameStats stats(t0);
  EXPECT_EQ(stats.summary(10), "");
  stats.frame_done(t0, t0 + 2ms, false);           // the first frame has no interval
  stats.frame_done(t0 + 10ms, t0 + 14ms, false);   // interval 10 ms
  stats.frame_done(t0 + 1000ms, t0 + 1006ms, true);  // after a sleep: no interval
  stats.frame_done(t0 + 1020ms, t0 + 1024ms, false);  // interval 20 ms
  EXPECT_EQ(stats.frame_index(), 4);
  EXPECT_DOUBLE_EQ(stats.last_work_ms(), 4.0);
  EXPECT_DOUBLE_EQ(stats.seconds(t0 + 1500ms), 1.5);

  stats.solved(3.0, false, t0);  // not requested: a solve time, no latency
  stats.solve_requested(t0 + 100ms);
  EXPECT_TRUE(stats.awaiting_solve());
  stats.solved(5.0, true, t0 + 108ms);  // another solve is queued: still waiting
  EXPECT_TRUE(stats.awaiting_solve());
  stats.solved(5.0, false, t0 + 112ms);
  EXPECT_FALSE(stats.awaiting_solve());
  EXPECT_EQ(stats.summary(10),
            "stats: vertices 10, frames 4, median frame work 4.00 ms, median frame interval 20.00 ms, "
            "median solve 5.00 ms, median live latency 12.00 ms (2 solves)");
}

TEST(UiFrameStats, AnOpenIsReportedOnceWithItsFirstFrame) {
  const FrameStats::Clock::time_point t0{};
  FrameStats stats(t0);
  EXPECT_EQ(stats.presented(t0 + 1s), "");  // no open yet
  stats.opened("face.glb", t0 + 2s, t0 + 2s + 1250ms);
  EXPECT_EQ(stats.presented(t0 + 3s + 500ms), "opened face.glb: read in 1.25 s, first frame at 1.50 s");
  EXPECT_EQ(stats.presented(t0 + 4s), "");  // once per open
}

}  // namespace
