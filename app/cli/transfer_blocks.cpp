#include "app/cli/transfer_blocks.h"

#include <algorithm>
#include <chrono>
#include <vector>

namespace sk::cli {

TransferResult transfer_in_blocks(const TransferTarget& target, const Positions& source_rest, int count,
                                  const TransferOptions& options, const SourceSculpt& source,
                                  const TakeSculpt& take, double& solve_seconds, const TransferProgress& progress) {
  const int block = std::max(1, options.sculpts_per_solve);
  solve_seconds = 0;
  TransferResult result;
  for (int first = 0; first < count; first += block) {
    std::vector<Positions> sources;
    for (int k = first; k < std::min(first + block, count); ++k) sources.push_back(source(k));
    std::vector<const Positions*> pointers;
    for (const Positions& s : sources) pointers.push_back(&s);
    const double done = first, size = static_cast<double>(sources.size());
    const TransferProgress block_progress =
        progress ? TransferProgress([&](double f) { return progress((done + f * size) / count); }) : TransferProgress();
    const auto start = std::chrono::steady_clock::now();
    result = transfer_sculpts(target, source_rest, pointers, options, block_progress);
    solve_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (size_t i = 0; i < result.sculpts.size(); ++i) take(first + static_cast<int>(i), std::move(result.sculpts[i]));
  }
  return result;
}

}  // namespace sk::cli
