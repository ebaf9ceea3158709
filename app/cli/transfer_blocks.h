// Transferring a library of sculpts with only one solve block's full positions in memory.
#pragma once
#include <functional>

#include "core/mesh/mesh.h"
#include "core/tools/transfer/transfer.h"

namespace sk::cli {

// Source sculpt k's full positions, and where its transfer goes once solved.
using SourceSculpt = std::function<Positions(int k)>;
using TakeSculpt = std::function<void(int k, Positions transferred)>;

// Transfers sculpts 0 … count−1 onto `target` in blocks of options.sculpts_per_solve, one
// transfer_sculpts call per block: transfer_sculpts solves in such blocks anyway, so the results
// are those of one call for all, while only one block's sources and results are held. Each result
// goes to `take` as soon as its block is solved; `progress` sees the fraction of all sculpts.
// Output: the last block's result (its degenerate-face counts; its sculpts moved out) and, in
// `solve_seconds`, the time spent in transfer_sculpts.
TransferResult transfer_in_blocks(const TransferTarget& target, const Positions& source_rest, int count,
                                  const TransferOptions& options, const SourceSculpt& source,
                                  const TakeSculpt& take, double& solve_seconds,
                                  const TransferProgress& progress = {});

}  // namespace sk::cli
