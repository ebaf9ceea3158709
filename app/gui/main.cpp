// sculptkit [FILE] [--window WxH] [--screenshot OUT.png] [--sample arm|sphere:N] [--sculpt NAME] [--view V] [--stats]
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "app/gui/app.h"
#include "core/numerics/blas_info.h"

namespace {

constexpr const char* kUsage =
    "usage: sculptkit [FILE] [--window WxH] [--screenshot OUT.png] [--sample arm|sphere:N] [--stats]\n"
    "  FILE           glTF/GLB/OBJ to open (default: the bundled sample arm)\n"
    "  --window WxH   window size in pixels (default 1280x800)\n"
    "  --screenshot   render the first frames, write the window as a PNG and exit\n"
    "  --sample       generated document when no FILE is given (sphere:N = quad sphere, 6N^2+2 vertices)\n"
    "  --sculpt       make the sculpt NAME active at start (e.g. for --screenshot)\n"
    "  --view         start from the front, side or top view\n"
    "  --stats        print frame time and live-solve latency medians on exit\n";

bool parse(int argc, char** argv, sk::gui::AppOptions& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else if (a == "--window") {
      const char* v = value();
      if (!v || std::sscanf(v, "%dx%d", &o.width, &o.height) != 2 || o.width < 200 || o.height < 150) {
        std::fprintf(stderr, "sculptkit: error: --window: expected WxH (at least 200x150)\n");
        return false;
      }
    } else if (a == "--screenshot") {
      const char* v = value();
      if (!v) { std::fprintf(stderr, "sculptkit: error: --screenshot: missing file name\n"); return false; }
      o.screenshot = v;
    } else if (a == "--sample") {
      const char* v = value();
      if (!v) { std::fprintf(stderr, "sculptkit: error: --sample: missing value\n"); return false; }
      o.sample = v;
    } else if (a == "--sculpt") {
      const char* v = value();
      if (!v) { std::fprintf(stderr, "sculptkit: error: --sculpt: missing name\n"); return false; }
      o.sculpt = v;
    } else if (a == "--view") {
      const char* v = value();
      const std::string view = v ? v : "";
      if (view != "front" && view != "side" && view != "top") {
        std::fprintf(stderr, "sculptkit: error: --view: expected front, side or top\n");
        return false;
      }
      o.view = view;
    } else if (a == "--stats") {
      o.print_stats = true;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "sculptkit: error: unknown option %s\n%s", a.c_str(), kUsage);
      return false;
    } else if (o.file.empty()) {
      o.file = a;
    } else {
      std::fprintf(stderr, "sculptkit: error: only one FILE may be given\n");
      return false;
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  sk::gui::AppOptions options;
  options.executable = argc > 0 ? argv[0] : "sculptkit";
  if (!parse(argc, argv, options)) return 2;
  sk::set_blas_threads(1);  // see blas_info.h: live solves must not fight the UI for the cores
  try {
    sk::gui::App app(options);
    return app.run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sculptkit: error: %s\n", e.what());
    return 1;
  }
}
