// PLACEHOLDER owned by the helper implementing this subcommand: replace this whole file.
#include "commands.h"
#include "error.h"

namespace sk::cli {
const char* const kInfoUsage = "not yet implemented\n";
int run_info(Args&) { throw sk::Error("info", "not implemented yet"); }
}  // namespace sk::cli
