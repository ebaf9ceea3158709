// The sculptkit-cli subcommands. Each lives in its own cmd_<name>.cpp and returns the exit code;
// it throws UsageError for wrong usage (exit 2) and sk::Error for bad input (exit 1).
#pragma once
#include <span>
#include <string>

#include "app/common/args.h"
#include "core/base/settings.h"

namespace sk::cli {

struct Command {
  const char* name;
  const char* summary;
  const char* usage;  // --help text, before the settings' lines
  int (*run)(Args& args);
  std::span<const Setting> settings;  // the tool's table: its --help lines are generated
};

// Every subcommand, in the order `sculptkit-cli --help` lists them (defined in main.cpp).
extern const Command kCommands[];
extern const int kNumCommands;

int run_info(Args& args);
int run_make_sample(Args& args);
int run_transfer(Args& args);
int run_refit(Args& args);
int run_compare(Args& args);
int run_bandage(Args& args);
int run_relax(Args& args);
int run_symmetry(Args& args);
int run_pack(Args& args);
int run_convert(Args& args);
int run_corrective(Args& args);

extern const char* const kInfoUsage;
extern const char* const kMakeSampleUsage;
extern const char* const kTransferUsage;
extern const char* const kRefitUsage;
extern const char* const kCompareUsage;
extern const char* const kBandageUsage;
extern const char* const kRelaxUsage;
extern const char* const kSymmetryUsage;
extern const char* const kPackUsage;
extern const char* const kConvertUsage;
extern const char* const kCorrectiveUsage;

}  // namespace sk::cli
