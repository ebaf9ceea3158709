// PLACEHOLDER owned by the helper implementing this subcommand: replace this whole file.
#include "commands.h"
#include "error.h"

namespace sk::cli {
const char* const kTransferUsage = "not yet implemented\n";
int run_transfer(Args&) { throw sk::Error("transfer", "not implemented yet"); }
}  // namespace sk::cli
