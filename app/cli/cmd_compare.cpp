// sculptkit-cli compare: RMS and max vertex distance between two shapes with the same vertices.
#include <cstdio>

#include "app/cli/commands.h"
#include "core/base/error.h"
#include "core/io/io.h"
#include "app/cli/shape_output.h"
#include "core/geometry/shape_distance.h"

namespace sk::cli {

const char* const kCompareUsage =
    "usage: sculptkit-cli compare A B [--align none|translation|rigid] [--sculpt NAME]\n"
    "\n"
    "Prints the RMS and max distance between corresponding vertices of A and B (absolute and\n"
    "relative to B's bounding-box diagonal), after moving A onto B by the best translation or\n"
    "rigid motion if --align says so (default none). Compares the rest shapes, or the sculpt\n"
    "NAME of both files with --sculpt.\n";

int run_compare(Args& args) {
  const auto align = args.value("--align");
  const auto sculpt = args.value("--sculpt");
  const auto files = args.positionals();
  args.finish();
  if (files.size() != 2) throw UsageError("expected two files A and B");
  const ShapeAlignment alignment = parse_shape_alignment(align.value_or("none"), "--align");
  Document a = load_document(files[0]);
  Document b = load_document(files[1]);
  if (a.num_vertices() != b.num_vertices())
    throw Error(files[0], "has " + std::to_string(a.num_vertices()) + " vertices but " + files[1] +
                              " has " + std::to_string(b.num_vertices()));
  const ShapeDistance d = measure_shape_distance(chosen_shape(a, sculpt, files[0]).positions,
                                                 chosen_shape(b, sculpt, files[1]).positions, alignment);
  std::printf("vertices: %d\nalign: %s\n", a.num_vertices(), align.value_or("none").c_str());
  std::printf("bbox diagonal (B): %.9g\n", d.diagonal);
  std::printf("rms: %.9g (relative %.3e)\n", d.rms, d.rms_relative());
  std::printf("max: %.9g (relative %.3e) at vertex %d\n", d.max, d.max_relative(), d.max_vertex);
  return 0;
}

}  // namespace sk::cli
