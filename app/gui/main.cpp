// sculptkit [FILE] [--window WxH] [--screenshot OUT.png] [--sample arm|sphere:N] [--sculpt NAME]
//           [--view V] [--autosave-seconds S] [--stats] [--list-shortcuts]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "app/common/args.h"
#include "app/gui/app.h"
#include "app/ui/commands.h"
#include "core/numerics/blas_info.h"

namespace {

using sk::cli::Args;
using sk::cli::UsageError;

constexpr const char* kUsage =
    "usage: sculptkit [FILE] [--window WxH] [--screenshot OUT.png] [--sample arm|sphere:N] [--stats]\n"
    "  FILE           glTF/GLB/OBJ to open (default: the bundled sample arm)\n"
    "  --window WxH   window size in pixels (default 1280x800)\n"
    "  --screenshot   render the first frames, write the window as a PNG and exit\n"
    "  --sample       generated document when no FILE is given (sphere:N = quad sphere, 6N^2+2 vertices)\n"
    "  --sculpt       make the sculpt NAME active at start (e.g. for --screenshot)\n"
    "  --view         start from the front, side or top view\n"
    "  --autosave-seconds S  write the recovery copy every S seconds when changed (default 60)\n"
    "  --stats        print frame time and live-solve latency medians on exit\n"
    "  --list-shortcuts  print every keyboard shortcut (X keysym, command) and exit\n";

// The value of `name`; a missing value is reported as `name: problem`.
std::optional<std::string> option(Args& args, const std::vector<std::string>& argv, const std::string& name,
                                  const std::string& problem) {
  if (!argv.empty() && argv.back() == name) throw UsageError(name + ": " + problem);
  return args.value(name);
}

sk::gui::AppOptions parse(const std::vector<std::string>& argv) {
  Args args(argv);
  sk::gui::AppOptions o;
  if (auto v = option(args, argv, "--window", "expected WxH (at least 200x150)")) {
    if (std::sscanf(v->c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 200 || o.height < 150)
      throw UsageError("--window: expected WxH (at least 200x150)");
  }
  if (auto v = option(args, argv, "--screenshot", "missing file name")) o.screenshot = *v;
  if (auto v = option(args, argv, "--sample", "missing value")) o.sample = *v;
  if (auto v = option(args, argv, "--sculpt", "missing name")) o.sculpt = *v;
  if (auto v = option(args, argv, "--view", "expected front, side or top")) {
    if (*v != "front" && *v != "side" && *v != "top") throw UsageError("--view: expected front, side or top");
    o.view = *v;
  }
  if (auto v = option(args, argv, "--autosave-seconds", "expected a positive number")) {
    char* end = nullptr;
    o.autosave_seconds = std::strtod(v->c_str(), &end);
    if (end == v->c_str() || *end != '\0' || !(o.autosave_seconds > 0) || !std::isfinite(o.autosave_seconds))
      throw UsageError("--autosave-seconds: expected a positive number");
  }
  o.print_stats = args.flag("--stats");
  o.list_shortcuts = args.flag("--list-shortcuts");
  const auto files = args.positionals();
  if (files.size() > 1) throw UsageError("only one FILE may be given");
  if (!files.empty()) o.file = files.front();
  args.finish();
  return o;
}

void list_shortcuts() {
  for (const sk::ui::Command& c : sk::ui::command_table())
    for (const sk::ui::KeyChord& k : c.keys) std::printf("%s\t%s\n", sk::ui::keysym(k).c_str(), c.label);
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> arguments(argv + (argc > 0 ? 1 : 0), argv + argc);
  if (Args(arguments).help_requested()) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  sk::gui::AppOptions options;
  try {
    options = parse(arguments);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sculptkit: error: %s\n%s", e.what(), kUsage);
    return 2;
  }
  if (options.list_shortcuts) {
    list_shortcuts();
    return 0;
  }
  options.executable = argc > 0 ? argv[0] : "sculptkit";
  sk::set_blas_threads(1);  // see blas_info.h: live solves must not fight the UI for the cores
  try {
    sk::gui::App app(options);
    return app.run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sculptkit: error: %s\n", e.what());
    return 1;
  }
}
