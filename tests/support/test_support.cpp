#include "tests/support/test_support.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/base/error.h"
#include "core/io/io.h"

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

std::string quoted(const std::string& s) { return "'" + s + "'"; }

int count_lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

std::set<std::string> folder_listing(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    names.insert(entry.path().filename());
  return names;
}

std::string write_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  EXPECT_TRUE(out.good()) << path;
  return path;
}

void expect_load_error_at(const std::string& path, const std::string& fragment) {
  try {
    load_document(path);
    ADD_FAILURE() << "no error for: " << fragment;
  } catch (const Error& e) {
    EXPECT_EQ(e.where(), path);
    EXPECT_NE(e.problem().find(fragment), std::string::npos) << e.what();
  }
}

CommandResult validate_gltf(const std::string& out, const std::string& in) {
  const std::string script = source_dir() + "/tests/tools/gltf-validator/validate.mjs";
  std::string command = "node";
  for (const std::string& arg : {script, out, in})
    if (!arg.empty()) command.append(" ").append(quoted(arg));
  return run_shell(command);
}

void expect_valid_gltf(const std::string& out, const std::string& in) {
  const CommandResult r = validate_gltf(out, in);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err << "(scripts/install-test-tools.sh installs the validator)";
}

}  // namespace sk::test
