// Fork-join loops on std::threads, the project's idiom for data-parallel loops (the other idiom,
// core/base/background_job.h, runs one computation beside the caller): a team of workers (the
// calling thread is worker 0) that each take one contiguous chunk of an index range. The loops
// it serves are coarse (one chunk per core, thousands of items each), so a team per call costs
// nothing measurable and needs no scheduler.
#pragma once
#include <algorithm>
#include <cstdint>
#include <thread>
#include <vector>

namespace sk {

// Threads for a loop over `items`: `requested` (0 = one per hardware thread), reduced so that each
// thread gets at least `min_items`; at least 1.
inline int team_size(int requested, std::int64_t items, std::int64_t min_items) {
  const int available =
      requested > 0 ? requested : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return static_cast<int>(std::clamp<std::int64_t>(items / std::max<std::int64_t>(min_items, 1), 1,
                                                   available));
}

// First index of chunk t when [0, count) is split into `chunks` contiguous chunks.
inline int chunk_begin(int count, int t, int chunks) {
  return static_cast<int>(static_cast<std::int64_t>(count) * t / chunks);
}

// Runs body(t) for every t in [0, threads), t = 0 on the calling thread; returns when all are done.
// body must not throw on a helper thread (t > 0).
template <class Body>
void run_team(int threads, const Body& body) {
  std::vector<std::jthread> helpers;
  helpers.reserve(std::max(threads - 1, 0));
  for (int t = 1; t < threads; ++t) helpers.emplace_back([&body, t] { body(t); });
  body(0);
}

// Runs body(begin, end) over [0, count) in contiguous chunks, one per thread of
// team_size(requested, count, min_chunk).
template <class Body>
void parallel_for(int count, int requested, int min_chunk, const Body& body) {
  const int threads = team_size(requested, count, min_chunk);
  run_team(threads, [&](int t) {
    body(chunk_begin(count, t, threads), chunk_begin(count, t + 1, threads));
  });
}

}  // namespace sk
