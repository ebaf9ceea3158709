// PLACEHOLDER owned by the helper implementing this subcommand: replace this whole file.
#include "commands.h"
#include "error.h"

namespace sk::cli {
const char* const kBandageUsage = "not yet implemented\n";
int run_bandage(Args&) { throw sk::Error("bandage", "not implemented yet"); }
}  // namespace sk::cli
