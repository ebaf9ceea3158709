#include "app/ui/frame_stats.h"

#include <algorithm>
#include <cstdio>
#include <utility>

namespace sk::ui {

namespace {

double ms(FrameStats::Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

double FrameStats::seconds(Clock::time_point now) const {
  return std::chrono::duration<double>(now - start_).count();
}

bool FrameStats::settle(bool working) {
  if (working || input_events_ > 0) quiet_frames_ = 0;
  else ++quiet_frames_;
  input_events_ = 0;
  return quiet_frames_ > kSettleFrames;
}

void FrameStats::frame_done(Clock::time_point start, Clock::time_point end, bool after_idle) {
  frame_work_ms_ = ms(end - start);
  frame_work_history_.push_back(frame_work_ms_);
  // The whole frame including the swap (where a software rasterizer does most of its work).
  if (!after_idle && frame_index_ > 0) frame_interval_history_.push_back(ms(start - last_frame_start_));
  last_frame_start_ = start;
  ++frame_index_;
}

void FrameStats::solve_requested(Clock::time_point now) {
  last_request_ = now;
  request_pending_ = true;
}

void FrameStats::solved(double solve_ms, bool busy, Clock::time_point now) {
  solve_ms_.push_back(solve_ms);
  if (!request_pending_) return;
  latency_ms_.push_back(ms(now - last_request_));
  if (!busy) request_pending_ = false;
}

std::string FrameStats::summary(int vertices) const {
  if (frame_work_history_.empty()) return "";
  char line[320];
  std::snprintf(line, sizeof line,
                "stats: vertices %d, frames %zu, median frame work %.2f ms, median frame interval "
                "%.2f ms, median solve %.2f ms, median live latency %.2f ms (%zu solves)",
                vertices, frame_work_history_.size(), median(frame_work_history_),
                median(frame_interval_history_), median({solve_ms_.begin(), solve_ms_.end()}),
                median({latency_ms_.begin(), latency_ms_.end()}), latency_ms_.size());
  return line;
}

void FrameStats::opened(std::string name, Clock::time_point started, Clock::time_point read) {
  opened_name_ = std::move(name);
  open_started_ = started;
  open_read_ = read;
}

std::string FrameStats::presented(Clock::time_point now) {
  if (opened_name_.empty()) return "";
  char line[64];
  std::snprintf(line, sizeof line, ": read in %.2f s, first frame at %.2f s", ms(open_read_ - open_started_) / 1e3,
                ms(now - open_started_) / 1e3);
  return "opened " + std::exchange(opened_name_, std::string()) + line;
}

}  // namespace sk::ui
