// PLACEHOLDER owned by the helper implementing this subcommand: replace this whole file.
#include "commands.h"
#include "error.h"

namespace sk::cli {
const char* const kMakeSampleUsage = "not yet implemented\n";
int run_make_sample(Args&) { throw sk::Error("make_sample", "not implemented yet"); }
}  // namespace sk::cli
