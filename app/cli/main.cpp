// sculptkit-cli: the headless front end of the sculptkit core, for pipelines and tests.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/shape_output.h"
#include "app/cli/tool_options.h"
#include "core/tools/bandage/bandage_settings.h"
#include "core/tools/relax/relax_settings.h"
#include "core/tools/symmetry/symmetry_settings.h"
#include "core/tools/transfer/transfer_settings.h"
#include "core/base/error.h"

namespace sk::cli {

const Command kCommands[] = {
    {"info", "print mesh, sculpt and BLAS facts about a file", kInfoUsage, run_info, {}},
    {"make-sample", "generate the bundled sample characters", kMakeSampleUsage, run_make_sample, {}},
    {"transfer", "refit a source character's sculpts onto a target", kTransferUsage, run_transfer, kTransferSettings},
    {"refit", "move every sculpt of a character onto its edited neutral", kRefitUsage, run_refit, kTransferSettings},
    {"compare", "RMS and max vertex distance between two shapes", kCompareUsage, run_compare, {}},
    {"bandage", "replace a selected region by a smooth surface", kBandageUsage, run_bandage, kBandageSettings},
    {"relax", "rest-aware relaxation inside a selection", kRelaxUsage, run_relax, kRelaxSettings},
    {"symmetry", "mirror map, flip, mirror, split into _L/_R, combine", kSymmetryUsage, run_symmetry, kSymmetrySettings},
    {"pack", "rest OBJ + sculpt OBJs as one glTF with morph targets", kPackUsage, run_pack, {}},
    {"convert", "glTF/OBJ <-> USD: morph targets <-> blend shapes", kConvertUsage, run_convert, {}},
    {"corrective", "a posed mesh sculpted elsewhere as a rest-space corrective", kCorrectiveUsage, run_corrective, {}},
};
const int kNumCommands = sizeof(kCommands) / sizeof(kCommands[0]);

namespace {

void print_overview(std::ostream& out) {
  out << "usage: sculptkit-cli <command> [options]   (sculptkit-cli <command> --help)\n\ncommands:\n";
  for (int i = 0; i < kNumCommands; ++i) {
    std::string name = kCommands[i].name;
    out << "  " << name << std::string(14 - name.size(), ' ') << kCommands[i].summary << '\n';
  }
}

// The command's --help: its text, then the lines generated from its settings table.
std::string usage_text(const Command& command) {
  return command.usage + settings_usage(command.settings);
}

}  // namespace
}  // namespace sk::cli

int main(int argc, char** argv) {
  using namespace sk::cli;
  if (argc < 2) {
    print_overview(std::cerr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_overview(std::cout);
    return 0;
  }
  const Command* command = nullptr;
  for (int i = 0; i < kNumCommands; ++i)
    if (name == kCommands[i].name) command = &kCommands[i];
  if (!command) {
    std::cerr << "sculptkit-cli: error: unknown command '" << name << "'\n";
    print_overview(std::cerr);
    return 2;
  }
  std::vector<std::string> command_argv(argv + 2, argv + argc);
  take_layer_option(command_argv);
  Args args(std::move(command_argv));
  if (args.help_requested()) {
    std::cout << usage_text(*command);
    return 0;
  }
  try {
    return command->run(args);
  } catch (const UsageError& e) {
    std::cerr << "sculptkit-cli " << command->name << ": usage error: " << e.what() << "\n\n"
              << usage_text(*command);
    return 2;
  } catch (const sk::Error& e) {
    std::cerr << "sculptkit-cli: error: " << e.what() << '\n';
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "sculptkit-cli: error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "sculptkit-cli: error: " << e.what() << '\n';
    return 1;
  }
}
