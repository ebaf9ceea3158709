// The window loop's clock and statistics without a window: when the loop may sleep until input,
// the work and interval of every frame, the solve times and the live latency (from a solve
// request to its result), the summary `--stats` prints on exit, and how long an open took to
// read its file and to show its first frame.
#pragma once
#include <chrono>
#include <deque>
#include <string>
#include <vector>

namespace sk::ui {

class FrameStats {
 public:
  using Clock = std::chrono::steady_clock;
  // Frames drawn after the last input before the loop sleeps (ImGui settles hover and animation).
  static constexpr int kSettleFrames = 3;

  explicit FrameStats(Clock::time_point start = Clock::now()) : start_(start) {}
  // Seconds since the start.
  double seconds(Clock::time_point now = Clock::now()) const;

  // Any input event (key, mouse, resize, focus, drop).
  void on_input() { ++input_events_; }
  // Start of a loop turn. `working`: something needs frames without input (a solve, a stroke).
  // True when nothing happened for kSettleFrames frames: the loop may wait for input.
  bool settle(bool working);
  // A frame's work ran from `start` to `end`; `after_idle` when the loop slept before it (its
  // interval would count the sleep).
  void frame_done(Clock::time_point start, Clock::time_point end, bool after_idle);
  int frame_index() const { return frame_index_; }
  double last_work_ms() const { return frame_work_ms_; }

  // A live solve was requested at `now`.
  void solve_requested(Clock::time_point now = Clock::now());
  // Waiting for the result of a request (the loop keeps drawing).
  bool awaiting_solve() const { return request_pending_; }
  // A solve finished in `solve_ms`; `busy`: another is already queued (the latency keeps counting).
  void solved(double solve_ms, bool busy, Clock::time_point now = Clock::now());

  // "stats: vertices …, frames …, median frame work …" ("" before the first frame).
  std::string summary(int vertices) const;

  // Opening `name` started at `started`; its file was read (the document built) at `read`.
  void opened(std::string name, Clock::time_point started, Clock::time_point read);
  // A frame was presented at `now`. The first one after opened() gives the open's log line,
  // "opened NAME: read in R s, first frame at F s" (both from the start of the open); else "".
  std::string presented(Clock::time_point now = Clock::now());

 private:
  Clock::time_point start_;
  int input_events_ = 0, quiet_frames_ = 0, frame_index_ = 0;
  double frame_work_ms_ = 0;
  std::vector<double> frame_work_history_, frame_interval_history_;
  Clock::time_point last_frame_start_ = start_;
  std::deque<double> solve_ms_, latency_ms_;
  Clock::time_point last_request_;
  bool request_pending_ = false;
  std::string opened_name_;  // "" when no open waits for its first frame
  Clock::time_point open_started_, open_read_;
};

}  // namespace sk::ui
