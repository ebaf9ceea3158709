// One computation on its own thread, the project's idiom for everything asynchronous (the other
// idiom, core/numerics/parallel.h, splits a data-parallel loop over a team of threads):
//   BackgroundJob<T> job([](const std::atomic<bool>& cancelled) { ...; return T{...}; });
//   if (job.ready()) T value = job.take();  // or wait(); take() rethrows what the callable threw
// cancel() sets the flag the callable may poll to stop early; the destructor (and assigning over
// a job) cancels and joins, so a job never outlives its owner.
//
// Threading: ready(), wait() and cancel() may be called from any thread; take() and the moves
// only by the owner, while no other thread waits.
#pragma once
#include <atomic>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <type_traits>
#include <utility>

namespace sk {

template <class T>
class BackgroundJob {
 public:
  BackgroundJob() = default;  // no job: valid() is false
  // Starts work(cancelled) on a new thread; work returns T (or nothing for T = void).
  template <class Work>
  explicit BackgroundJob(Work work) : state_(std::make_unique<State>()) {
    thread_ = std::thread([state = state_.get(), work = std::move(work)]() mutable {
      state->run(work);
    });
  }
  ~BackgroundJob() { discard(); }
  BackgroundJob(BackgroundJob&&) noexcept = default;
  BackgroundJob& operator=(BackgroundJob&& other) noexcept {
    if (this != &other) {
      discard();
      state_ = std::move(other.state_);
      thread_ = std::move(other.thread_);
    }
    return *this;
  }

  // A job was started and its result not taken yet.
  bool valid() const { return state_ != nullptr; }
  // The callable has returned or thrown (false without a job).
  bool ready() const {
    if (!state_) return false;
    std::lock_guard lock(state_->mutex);
    return state_->finished;
  }
  // Blocks until the callable has returned or thrown (returns at once without a job).
  void wait() const {
    if (!state_) return;
    std::unique_lock lock(state_->mutex);
    state_->finished_changed.wait(lock, [this] { return state_->finished; });
  }
  // Waits, then hands over the result or rethrows the callable's exception; the job is then
  // empty. Requires valid().
  T take() {
    thread_.join();
    const std::unique_ptr<State> state = std::move(state_);
    if (state->error) std::rethrow_exception(state->error);
    if constexpr (!std::is_void_v<T>) return std::move(*state->value);
  }
  // Asks the callable to stop: sets the flag it was given.
  void cancel() {
    if (state_) state_->cancelled = true;
  }
  bool cancel_requested() const { return state_ && state_->cancelled; }

 private:
  struct NoValue {};
  using Value = std::conditional_t<std::is_void_v<T>, NoValue, T>;

  struct State {
    std::atomic<bool> cancelled{false};
    std::mutex mutex;
    std::condition_variable finished_changed;
    bool finished = false;  // guarded by mutex; value and error are set before it
    std::optional<Value> value;
    std::exception_ptr error;

    template <class Work>
    void run(Work& work) {
      try {
        if constexpr (std::is_void_v<T>)
          work(std::as_const(cancelled));
        else
          value.emplace(work(std::as_const(cancelled)));
      } catch (...) {
        error = std::current_exception();
      }
      {
        std::lock_guard lock(mutex);
        finished = true;
      }
      finished_changed.notify_all();
    }
  };

  // Cancels and joins a running job and drops its result.
  void discard() {
    if (!state_) return;
    cancel();
    thread_.join();
    state_.reset();
  }

  std::unique_ptr<State> state_;
  std::thread thread_;
};

}  // namespace sk
