// sculptkit-cli info FILE: what a rigger wants to know before working on a file.
#include <cstdio>
#include <iostream>
#include <sstream>

#include "core/numerics/blas_info.h"
#include "app/cli/commands.h"
#include "core/io/io.h"
#include "core/io/gltf.h"

namespace sk::cli {

const char* const kInfoUsage =
    "usage: sculptkit-cli info FILE\n"
    "\n"
    "Prints the mesh of FILE (.obj, .gltf, .glb): vertices (welded and as stored in the file),\n"
    "faces (quads / triangles / n-gons), connected components, boundary loops, every sculpt with\n"
    "its largest vertex displacement, load warnings, and the BLAS library the solvers use.\n";

namespace {

std::string format_name(FileFormat format) {
  switch (format) {
    case FileFormat::obj: return "OBJ";
    case FileFormat::gltf: return "glTF";
    default: return "glTF binary";
  }
}

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

}  // namespace

int run_info(Args& args) {
  const std::vector<std::string> files = args.positionals();
  args.finish();
  if (files.size() != 1) throw UsageError("expected exactly one FILE");
  const Document doc = load_document(files[0]);
  const Topology& t = *doc.topology;
  std::ostringstream out;
  out << "file:            " << doc.path << " (" << format_name(doc.format) << ")\n";
  out << "vertices:        " << doc.num_vertices();
  if (doc.gltf)
    out << " welded (" << gltf_file_vertex_count(doc) << " in the file)";
  out << '\n';
  out << "faces:           " << t.num_faces() << " (" << t.num_quads() << " quads, "
      << t.num_triangles() << " triangles, " << t.num_ngons() << " n-gons)\n";
  out << "components:      " << t.num_components() << '\n';
  out << "boundary loops:  " << t.num_boundary_loops() << '\n';
  if (!t.non_manifold_faces().empty())
    out << "non-manifold:    " << t.non_manifold_faces().size() << " faces\n";
  out << "bounding box:    diagonal " << number(bounding_box_diagonal(doc.rest)) << '\n';
  out << "sculpts:         " << doc.sculpts.size() << '\n';
  for (const Sculpt& sculpt : doc.sculpts) {
    const double max_move = (sculpt.positions - doc.rest).rowwise().norm().maxCoeff();
    out << "  " << sculpt.name << "  max displacement " << number(max_move) << '\n';
  }
  for (const std::string& warning : doc.warnings) out << "warning:         " << warning << '\n';
  out << "BLAS:            " << loaded_blas_description() << '\n';
  std::cout << out.str();
  return 0;
}

}  // namespace sk::cli
