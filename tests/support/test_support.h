// Helpers shared by the unit tests: paths to data, temp folders, running the CLI.
#pragma once
#include <string>

namespace sk::test {

// Root of the repository and of ../shared/data (compile-time paths).
std::string source_dir();
std::string shared_data_dir();
std::string ict_dir();  // ../shared/data/ict-facekit

// A fresh empty folder under the build's temp area, removed by nothing (inspect after failure).
std::string make_temp_dir(const std::string& name);

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};
// Runs sculptkit-cli with the given argument string (shell-quoted by the caller).
CommandResult run_cli(const std::string& arguments);
// Runs any shell command line.
CommandResult run_shell(const std::string& command_line);

}  // namespace sk::test
