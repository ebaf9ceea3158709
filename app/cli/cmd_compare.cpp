// PLACEHOLDER owned by the helper implementing this subcommand: replace this whole file.
#include "commands.h"
#include "error.h"

namespace sk::cli {
const char* const kCompareUsage = "not yet implemented\n";
int run_compare(Args&) { throw sk::Error("compare", "not implemented yet"); }
}  // namespace sk::cli
