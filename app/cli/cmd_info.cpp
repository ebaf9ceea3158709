// sculptkit-cli info FILE: what a rigger wants to know before working on a file.
#include <cstdio>
#include <iostream>
#include <sstream>

#include "core/numerics/blas_info.h"
#include "app/cli/commands.h"
#include "core/io/io.h"
#include "core/io/gltf/gltf.h"
#include "core/io/usd_bridge.h"

namespace sk::cli {

const char* const kInfoUsage =
    "usage: sculptkit-cli info FILE\n"
    "\n"
    "Prints the mesh of FILE (.obj, .gltf, .glb, .usd*): vertices (welded and as stored in the file),\n"
    "faces (quads / triangles / n-gons), connected components, boundary loops, the world-space\n"
    "bounding box, every sculpt with its largest vertex displacement, load warnings, and the BLAS\n"
    "library the solvers use. For glTF also the scene's parts (node, mesh, vertices; a mesh\n"
    "shown by several nodes is one part per node) and, per sculpt, the meshes that carry it.\n"
    "For USD the mesh prims (one part per instance) and the inbetween shapes kept untouched.\n";

namespace {

std::string format_name(FileFormat format) {
  switch (format) {
    case FileFormat::obj: return "OBJ";
    case FileFormat::gltf: return "glTF";
    case FileFormat::usd: return "USD";
    default: return "glTF binary";
  }
}

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

std::string triple(const Eigen::RowVector3d& v) {
  std::ostringstream text;
  text << '(' << number(v[0]) << ", " << number(v[1]) << ", " << number(v[2]) << ')';
  return text.str();
}

std::string joined(const std::vector<std::string>& names) {
  std::ostringstream text;
  for (size_t i = 0; i < names.size(); ++i) text << (i ? ", " : "") << names[i];
  return names.empty() ? "(no mesh)" : text.str();
}

// Every node showing a mesh, in world space: a linked duplicate is one part per node.
void print_parts(const Document& doc, std::ostream& out) {
  const std::vector<GltfPartInfo> parts = gltf_parts(doc);
  if (parts.empty()) return;
  out << "parts:           " << parts.size() << '\n';
  for (const GltfPartInfo& part : parts) {
    const Positions x = doc.rest.middleRows(part.first_vertex, part.vertex_count);
    out << "  " << part.node << "  mesh " << part.mesh << "  " << part.vertex_count << " vertices"
        << (part.mirrored ? " (mirrored)" : "") << "  min " << triple(x.colwise().minCoeff())
        << " max " << triple(x.colwise().maxCoeff()) << '\n';
  }
}

// Every UsdGeomMesh (instance proxies included) and the inbetweens the tools leave untouched.
void print_usd_parts(const Document& doc, std::ostream& out) {
  const std::vector<UsdPartInfo> parts = usd_parts(doc);
  if (parts.empty()) return;
  out << "parts:           " << parts.size() << '\n';
  for (const UsdPartInfo& part : parts)
    out << "  " << part.prim << "  " << part.vertex_count << " vertices"
        << (part.instanced ? " (instance)" : "") << '\n';
  for (const std::string& note : usd_notes(doc)) out << "inbetween:       " << note << '\n';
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
  out << "bounding box:    diagonal " << number(bounding_box_diagonal(doc.rest)) << ", min "
      << triple(doc.rest.colwise().minCoeff()) << ", max " << triple(doc.rest.colwise().maxCoeff()) << '\n';
  print_parts(doc, out);
  print_usd_parts(doc, out);
  out << "sculpts:         " << doc.sculpts.size() << '\n';
  for (size_t s = 0; s < doc.sculpts.size(); ++s) {
    const Sculpt& sculpt = doc.sculpts[s];
    const double max_move = (doc.sculpt_positions(static_cast<int>(s)) - doc.rest).rowwise().norm().maxCoeff();
    out << "  " << sculpt.name << "  max displacement " << number(max_move);
    if (doc.gltf) out << "  on: " << joined(gltf_meshes_with_sculpt(doc, static_cast<int>(s)));
    out << '\n';
  }
  for (const std::string& warning : doc.warnings) out << "warning:         " << warning << '\n';
  out << "BLAS:            " << loaded_blas_description() << '\n';
  std::cout << out.str();
  return 0;
}

}  // namespace sk::cli
