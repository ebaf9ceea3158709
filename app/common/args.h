// Minimal command-line parsing shared by both programs: the sculptkit-cli subcommands and the app.
#pragma once
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sk::cli {

// Thrown for wrong usage: the CLI prints the message and the subcommand's usage, exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Options of the form --name VALUE, --name=VALUE, -o VALUE, repeated options and flags.
// Every option a subcommand reads must be declared; leftovers are reported as usage errors.
class Args {
 public:
  explicit Args(std::vector<std::string> argv);

  bool help_requested() const;
  // Single-valued option; UsageError if given twice.
  std::optional<std::string> value(const std::string& name);
  std::string required(const std::string& name);
  // Every value of a repeatable option, in order.
  std::vector<std::string> values(const std::string& name);
  // Boolean flag without value.
  bool flag(const std::string& name);
  double number(const std::string& name, double fallback);
  int integer(const std::string& name, int fallback);
  // Positional arguments (not starting with '-').
  std::vector<std::string> positionals();
  // Throws UsageError naming the first argument no accessor consumed.
  void finish() const;

 private:
  std::vector<std::string> argv_;
  std::vector<bool> used_;
};

// The value of an enum option (`fallback` when absent) read by a core parse_<enum>(name, where);
// an unknown name is a usage error carrying the parser's message.
template <class Parse>
auto enum_option(Args& args, const std::string& name, const std::string& fallback, Parse parse) {
  try {
    return parse(args.value(name).value_or(fallback), name);
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
}

// Splits "a,b,c" into its non-empty parts.
std::vector<std::string> split_list(const std::string& list);

}  // namespace sk::cli
