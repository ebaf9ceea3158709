// PLACEHOLDER owned by the helper implementing this subcommand: replace this whole file.
#include "commands.h"
#include "error.h"

namespace sk::cli {
const char* const kRelaxUsage = "not yet implemented\n";
int run_relax(Args&) { throw sk::Error("relax", "not implemented yet"); }
}  // namespace sk::cli
