#include "core/base/error.h"
#include "core/tools/transfer/transfer.h"

namespace sk {

void check_transfer_options(const TransferOptions& o) {
  using namespace transfer_settings;
  check_setting("transfer", static_tolerance, o.static_tolerance);
  check_setting("transfer", sculpts_per_solve, o.sculpts_per_solve);
  check_setting("transfer", threads, o.threads);
  for (double w : o.mask)
    if (const std::string problem = setting_problem(mask, w); !problem.empty())
      throw Error("mask", "weights " + problem);
}

}  // namespace sk
