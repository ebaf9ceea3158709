// Helpers shared by the unit tests: paths to data, temp folders, running the CLI.
#pragma once
#include <set>
#include <string>

#include "core/mesh/document.h"

namespace sk::test {

// Applies `edit` to a dense copy of the document's sculpt `index` and stores the result.
template <class Edit>
void edit_sculpt(Document& doc, int index, const Edit& edit) {
  Positions shape = doc.sculpt_positions(index);
  edit(shape);
  doc.set_sculpt_positions(index, shape);
}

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

// `s` in single quotes, for a shell command line (s must not contain a single quote).
std::string quoted(const std::string& s);

// Number of '\n' in `text`.
int count_lines(const std::string& text);

// Names of the entries of folder `dir`.
std::set<std::string> folder_listing(const std::string& dir);

// Writes `bytes` to `path` (binary, truncating; expects success) and returns `path`.
std::string write_file(const std::string& path, const std::string& bytes);

// Expects load_document(path) to throw an sk::Error whose where() is `path` and whose problem()
// contains `fragment`.
void expect_load_error_at(const std::string& path, const std::string& fragment);

// The Khronos glTF-Validator (tests/tools/gltf-validator/validate.mjs) on a written file: one
// line per error and, given the glTF input, per UNUSED_OBJECT, each beyond what the input already
// has (by code and pointer); exit code 0 when there is none.
CommandResult validate_gltf(const std::string& out, const std::string& in = "");

// Expects validate_gltf(out, in) to find nothing.
void expect_valid_gltf(const std::string& out, const std::string& in = "");

}  // namespace sk::test
