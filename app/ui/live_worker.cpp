#include "app/ui/live_worker.h"

#include <chrono>
#include <exception>

namespace sk::ui {

LiveWorker::LiveWorker()
    : serving_([this](const std::atomic<bool>& stopping) { serve(stopping); }) {}

// serving_, the last member, is destroyed first: it joins the loop before the rest goes.
LiveWorker::~LiveWorker() {
  {
    std::lock_guard lock(mutex_);
    serving_.cancel();
    pending_ = nullptr;
    cancel_running_ = true;
  }
  wake_.notify_all();
}

std::uint64_t LiveWorker::submit(LiveJob job) {
  std::uint64_t generation;
  {
    std::lock_guard lock(mutex_);
    generation = next_generation_++;
    pending_ = std::move(job);
    pending_generation_ = generation;
  }
  wake_.notify_one();
  return generation;
}

std::optional<LiveResult> LiveWorker::take_result() {
  std::lock_guard lock(mutex_);
  if (!finished_ || finished_->generation <= last_taken_ || finished_->generation <= discard_up_to_)
    return std::nullopt;
  last_taken_ = finished_->generation;
  std::optional<LiveResult> out = std::move(finished_);
  finished_.reset();
  return out;
}

void LiveWorker::cancel() {
  std::lock_guard lock(mutex_);
  pending_ = nullptr;
  discard_up_to_ = next_generation_ - 1;
  finished_.reset();
  if (running_generation_ != 0) cancel_running_ = true;
}

void LiveWorker::wait_idle() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [this] { return !pending_ && running_generation_ == 0; });
}

bool LiveWorker::busy() const {
  std::lock_guard lock(mutex_);
  return pending_ || running_generation_ != 0;
}

void LiveWorker::serve(const std::atomic<bool>& stopping) {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stopping || pending_; });
    if (stopping) return;
    LiveJob job = std::move(pending_);
    pending_ = nullptr;
    running_generation_ = pending_generation_;
    cancel_running_ = false;
    lock.unlock();

    LiveResult result;
    result.generation = running_generation_;
    const auto start = std::chrono::steady_clock::now();
    try {
      result.positions = job(cancel_running_);
    } catch (const std::exception& e) {
      result.error = e.what();
      result.positions.resize(0, 3);
    }
    result.solve_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    job = nullptr;

    lock.lock();
    // Publish unless cancelled meanwhile or a newer result is already waiting (cannot happen with
    // one worker, but the rule is what the viewport relies on).
    if (!cancel_running_ && result.generation > discard_up_to_ &&
        (!finished_ || finished_->generation < result.generation))
      finished_ = std::move(result);
    running_generation_ = 0;
    if (!pending_) idle_.notify_all();
  }
}

}  // namespace sk::ui
