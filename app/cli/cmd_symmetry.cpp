// sculptkit-cli symmetry: the mirror map of a character and the sculpt operations of
// core/tools/symmetry (flip, mirror, split into _L/_R, combine).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "app/cli/commands.h"
#include "app/cli/shape_output.h"
#include "app/cli/tool_options.h"
#include "core/base/error.h"
#include "core/io/document_parts.h"
#include "core/io/io.h"
#include "core/tools/symmetry/symmetry_ops.h"

namespace sk::cli {

const char* const kSymmetryUsage =
    "usage:\n"
    "  sculptkit-cli symmetry map     --mesh IN\n"
    "  sculptkit-cli symmetry flip    --mesh IN --sculpt NAME [--as NEW] -o OUT\n"
    "  sculptkit-cli symmetry mirror  --mesh IN --sculpt NAME [--keep +|-] -o OUT\n"
    "  sculptkit-cli symmetry split   --mesh IN --sculpt NAME [--width W] -o OUT\n"
    "  sculptkit-cli symmetry combine --mesh IN --sculpt A --sculpt B ... [--as NEW] -o OUT\n"
    "  every command also takes [--plane x|y|z|A,B,C,D] [--by position|topology]\n"
    "                           [--tolerance T] [--seam-edge V1,V2]\n"
    "\n"
    "IN is a glTF document, whose morph targets are the sculpts (NAME names one; OUT is IN with\n"
    "the result added or replaced), or an OBJ rest, in which case each --sculpt is an OBJ shape\n"
    "file and OUT an OBJ shape (split writes OUT_L.obj and OUT_R.obj beside OUT instead).\n"
    "\n"
    "  map      print the matched fraction, the seam vertex count and the unmatched count\n"
    "  flip     the other side's version; the new sculpt is named by swapping _L/_R, .L/.R or\n"
    "           Left/Right in NAME, or NEW\n"
    "  mirror   make NAME symmetric: keep the + side (default) or the - side of the plane and\n"
    "           copy its displacement onto the other side\n"
    "  split    NAME_L and NAME_R with a smooth falloff W scene units wide across the plane\n"
    "           (default: a tenth of the rest's extent across it); L + R equals NAME\n"
    "  combine  the sum of the sculpts' displacements (default name: A without its _L/_R)\n"
    "\n"
    "  --plane P       x (default), y, z or the plane Ax+By+Cz+D=0; its + side is the\n"
    "                  character's left (_L)\n"
    "  --seam-edge V1,V2  seed the topological map with an edge on the seam (0-based vertices)\n"
    "Displacements cross over through each vertex's local rest frame, so a flip on an asymmetric\n"
    "rest still looks like the original sculpt on the other side.\n"
    "Symmetry settings:\n";

namespace {

struct Request {
  std::string action, mesh, out;
  std::vector<std::string> sculpts;
  std::optional<std::string> as, keep;
  std::optional<double> width;
  SymmetryMapOptions map;
};

std::array<int, 2> parse_seam_edge(const std::string& text) {
  const std::vector<std::string> parts = split_list(text);
  try {
    if (parts.size() == 2) return {std::stoi(parts[0]), std::stoi(parts[1])};
  } catch (const std::exception&) {
  }
  throw UsageError("--seam-edge must be two vertex indices V1,V2");
}

Request read_request(Args& args) {
  Request r;
  r.mesh = args.required("--mesh");
  r.out = args.value("-o").value_or("");
  r.sculpts = args.values("--sculpt");
  r.as = args.value("--as");
  r.keep = args.value("--keep");
  if (const double width = setting_option(args, symmetry_settings::width); std::isfinite(width))
    r.width = width;
  try {
    r.map.plane = parse_symmetry_plane(args.value("--plane").value_or("x"), "--plane");
  } catch (const Error& e) {
    throw UsageError(e.what());
  }
  r.map.match = choice_option(args, symmetry_settings::by, parse_symmetry_match);
  r.map.tolerance = setting_option(args, symmetry_settings::tolerance);
  if (const auto edge = args.value("--seam-edge")) r.map.seam_edge = parse_seam_edge(*edge);
  const std::vector<std::string> rest = args.positionals();
  if (rest.size() != 1) throw UsageError("expected one action: map, flip, mirror, split or combine");
  r.action = rest[0];
  args.finish();
  return r;
}

// Refuses options the action does not take and checks the ones it needs.
void check_request(const Request& r) {
  const bool map = r.action == "map", combine = r.action == "combine";
  if (!map && r.action != "flip" && r.action != "mirror" && r.action != "split" && !combine)
    throw UsageError("unknown action '" + r.action + "'");
  if (map) {
    if (!r.sculpts.empty() || !r.out.empty()) throw UsageError("map takes no --sculpt and no -o");
  } else {
    if (r.out.empty()) throw UsageError(r.action + " needs -o OUT");
    if (combine ? r.sculpts.size() < 2 : r.sculpts.size() != 1)
      throw UsageError(combine ? "combine needs two or more --sculpt" : r.action + " needs one --sculpt");
  }
  if (r.as && r.action != "flip" && !combine) throw UsageError("--as is for flip and combine");
  if (r.keep && r.action != "mirror") throw UsageError("--keep is for mirror");
  if (r.width && r.action != "split") throw UsageError("--width is for split");
}

bool is_obj(const std::string& path) { return lower_extension(path) == ".obj"; }

// The document: a glTF with its morph targets, or an OBJ rest with the --sculpt files as sculpts
// (renamed to the paths given, so they are found by the same names).
Document load_input(const Request& r) {
  if (!is_obj(r.mesh)) return load_document(r.mesh);
  Document doc = load_sculpt_set(r.mesh, r.sculpts);
  for (size_t i = 0; i < r.sculpts.size(); ++i) doc.sculpts[i].name = r.sculpts[i];
  return doc;
}

Positions sculpt_of(const Document& doc, const std::string& name, const std::string& path) {
  const int index = doc.find_sculpt(name);
  if (index < 0) throw Error(path, "has no sculpt named '" + name + "'");
  return doc.sculpt_positions(index);
}

// What a symmetry operation on `source` may change: the parts carrying it and their partners.
struct Scope {
  std::vector<Part> parts;
  PartMask mask;
};

Scope symmetry_scope(const Document& doc, const std::string& source, const SymmetryMap& map) {
  Scope scope{document_parts(doc), {}};
  scope.mask = mirror_scope(scope.parts, parts_carrying(scope.parts, source), map);
  std::string names;
  for (size_t p = 0; p < scope.parts.size(); ++p)
    if (scope.mask[p]) names += (names.empty() ? "" : ", ") + scope.parts[p].node;
  std::printf("acts on %s\n", names.empty() ? "no part" : names.c_str());
  return scope;
}

// Adds a sculpt, or replaces the one of that name, changing only the scope's parts; says which.
void put_sculpt(Document& doc, const Scope& scope, const std::string& name, Positions positions) {
  const int index = doc.find_sculpt(name);
  keep_outside(scope.parts, scope.mask, index < 0 ? doc.rest : doc.sculpt_positions(index), positions);
  std::printf("%s sculpt '%s'\n", index < 0 ? "added" : "replaced", name.c_str());
  if (index < 0)
    doc.add_sculpt(name, positions);
  else
    doc.set_sculpt_positions(index, positions);
}

void print_map(const SymmetryMap& map, const std::string& path) {
  int faces = 0;
  for (int g : map.face_partner) faces += g >= 0;
  std::printf("%s: matched %.2f%% of the vertices by %s (%d of %d), %d on the seam, %d unmatched; "
              "%d of %zu faces mirrored\n",
              path.c_str(), 100 * map.matched_fraction(), symmetry_match_name(map.match),
              map.num_vertices() - map.num_unmatched, map.num_vertices(), map.num_seam,
              map.num_unmatched, faces, map.face_partner.size());
  if (map.num_unmatched > 0) {
    std::printf("first unmatched vertices:");
    for (size_t i = 0; i < map.unmatched.size() && i < 10; ++i) std::printf(" %d", map.unmatched[i]);
    std::printf("\n");
  }
}

double split_width(const Request& r, const Document& doc, const SymmetryPlane& plane) {
  return r.width ? *r.width : default_split_width(doc.rest, plane);
}

// OUT_L.obj and OUT_R.obj beside OUT.
std::array<std::string, 2> split_paths(const std::string& out) {
  const std::filesystem::path p(out);
  const std::string stem = (p.parent_path() / p.stem()).string();
  return {stem + "_L.obj", stem + "_R.obj"};
}

std::string flip_name(const Request& r) {
  if (r.as) return *r.as;
  const std::string name = flipped_sculpt_name(r.sculpts[0]);
  if (name.empty())
    throw UsageError("'" + r.sculpts[0] + "' has no _L/_R, .L/.R or Left/Right to swap: give --as NEW");
  return name;
}

// OBJ: writes the shape to OUT; glTF: adds or replaces sculpt `name` and writes the document.
void emit(const Request& r, Document& doc, const Scope& scope, const std::string& name, Positions result) {
  if (is_obj(r.mesh)) {
    write_obj_shape(doc, result, r.out);
  } else {
    put_sculpt(doc, scope, name, std::move(result));
    save_and_warn(doc, r.out);
  }
  std::printf("wrote %s\n", r.out.c_str());
}

void run_split(const Request& r, Document& doc, const Scope& scope, const SymmetryOps& ops,
               const SymmetryPlane& plane) {
  const double width = split_width(r, doc, plane);
  SplitSculpt halves = ops.split(sculpt_of(doc, r.sculpts[0], r.mesh), width);
  std::printf("split with a %g wide falloff", width);
  if (halves.num_inexact > 0) std::printf(" (%d coordinates combine to within an ulp)", halves.num_inexact);
  std::printf("\n");
  if (is_obj(r.mesh)) {
    const auto paths = split_paths(r.out);
    for (const auto& path : paths) refuse_to_overwrite(path, {r.mesh, r.sculpts[0]});
    write_obj_shape(doc, halves.left, paths[0]);
    write_obj_shape(doc, halves.right, paths[1]);
    std::printf("wrote %s and %s\n", paths[0].c_str(), paths[1].c_str());
    return;
  }
  const auto names = split_sculpt_names(r.sculpts[0]);
  put_sculpt(doc, scope, names[0], std::move(halves.left));
  put_sculpt(doc, scope, names[1], std::move(halves.right));
  save_and_warn(doc, r.out);
  std::printf("wrote %s\n", r.out.c_str());
}

void run_combine(const Request& r, Document& doc) {
  std::vector<Positions> shapes;
  for (const auto& s : r.sculpts) shapes.push_back(sculpt_of(doc, s, r.mesh));
  std::vector<const Positions*> parts;
  for (const Positions& s : shapes) parts.push_back(&s);
  // The default name: the first sculpt's (an OBJ shape's file stem) without its side, e.g.
  // smile_L → smile.
  const std::string first = is_obj(r.mesh) ? std::filesystem::path(r.sculpts[0]).stem().string() : r.sculpts[0];
  std::vector<Part> all = document_parts(doc);
  const PartMask every(all.size(), true);
  emit(r, doc, {std::move(all), every}, r.as.value_or(combined_sculpt_name(first)), combine_sculpts(doc.rest, parts));
}

}  // namespace

int run_symmetry(Args& args) {
  const Request r = read_request(args);
  check_request(r);
  if (!r.out.empty()) {
    std::vector<std::string> inputs = r.sculpts;
    inputs.push_back(r.mesh);
    refuse_to_overwrite(r.out, inputs);
  }
  if (is_obj(r.mesh) && r.as && r.action == "flip")
    throw UsageError("--as is for glTF documents (an OBJ flip writes its shape to OUT)");
  Document doc = load_input(r);
  if (r.action == "combine") {
    run_combine(r, doc);
    return 0;
  }
  const SymmetryMap map = compute_symmetry_map(*doc.topology, doc.rest, r.map);
  if (r.action == "map") {
    print_map(map, r.mesh);
    return 0;
  }
  const SymmetryOps ops(*doc.topology, doc.rest, map, r.map.plane, r.mesh);
  const Positions sculpt = sculpt_of(doc, r.sculpts[0], r.mesh);
  const Scope scope = symmetry_scope(doc, r.sculpts[0], map);
  if (r.action == "split")
    run_split(r, doc, scope, ops, r.map.plane);
  else if (r.action == "flip")
    emit(r, doc, scope, is_obj(r.mesh) ? "" : flip_name(r), ops.flip(sculpt));
  else
    emit(r, doc, scope, r.sculpts[0], ops.mirror(sculpt, parse_mirror_side(r.keep.value_or("+"), "--keep")));
  return 0;
}

}  // namespace sk::cli
