#include "test_support.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace sk::test {

std::string source_dir() { return SK_SOURCE_DIR; }
std::string shared_data_dir() { return SK_SHARED_DATA_DIR; }
std::string ict_dir() { return shared_data_dir() + "/ict-facekit"; }

std::string make_temp_dir(const std::string& name) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() /
                 ("sculptkit-test-" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

CommandResult run_shell(const std::string& command_line) {
  const std::string dir = make_temp_dir("shell-capture");
  const std::string out_path = dir + "/out", err_path = dir + "/err";
  const std::string full = command_line + " >" + out_path + " 2>" + err_path + " </dev/null";
  int status = std::system(full.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  auto slurp = [](const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  result.out = slurp(out_path);
  result.err = slurp(err_path);
  return result;
}

CommandResult run_cli(const std::string& arguments) {
  return run_shell(std::string("'") + SK_CLI_PATH + "' " + arguments);
}

}  // namespace sk::test
