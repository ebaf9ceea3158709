#include "core/tools/solver_cache.h"

namespace sk {

bool precompute_serves(std::span<const Setting> table, std::span<const double> built,
                       std::span<const double> wanted) {
  if (built.size() != table.size() || wanted.size() != table.size()) return false;
  for (size_t i = 0; i < table.size(); ++i)
    if (table[i].precompute && built[i] != wanted[i]) return false;
  return true;
}

}  // namespace sk
