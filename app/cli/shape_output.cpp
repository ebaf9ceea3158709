#include "app/cli/shape_output.h"

#include <cstdio>

#include "core/base/atomic_file.h"
#include "core/base/error.h"
#include "core/io/io.h"
#include "core/io/document_parts.h"

namespace sk::cli {

ChosenShape chosen_shape(const Document& doc, const std::optional<std::string>& sculpt_name,
                         const std::string& path) {
  if (!sculpt_name) return {-1, doc.rest};
  const int index = doc.find_sculpt(*sculpt_name);
  if (index < 0) throw Error(path, "has no sculpt named '" + *sculpt_name + "'");
  return {index, doc.sculpt_positions(index)};
}

void put_back(Document& doc, const ChosenShape& chosen) {
  if (chosen.sculpt < 0) doc.set_rest(chosen.positions);
  else doc.set_sculpt_positions(chosen.sculpt, chosen.positions);
}

VertexWeights scoped_selection(const Document& doc, const std::optional<std::string>& sculpt_name,
                               const std::optional<std::string>& parts_spec, VertexWeights selection,
                               const std::string& path) {
  const std::vector<Part> parts = document_parts(doc);
  const PartMask scope = parts_spec ? parse_parts_spec(parts, *parts_spec, path)
                         : sculpt_name ? parts_carrying(parts, *sculpt_name)
                                       : PartMask(parts.size(), true);
  const IgnoredSelection ignored = restrict_selection(parts, scope, selection);
  if (ignored.total() > 0)
    std::printf("%s (%s)\n", ignored.describe(parts).c_str(),
                parts_spec ? "not in --parts" : "their mesh has no such sculpt; --parts widens the scope");
  return selection;
}

void refuse_to_overwrite(const std::string& out_path, const std::vector<std::string>& inputs) {
  for (const auto& input : inputs)
    if (same_file(out_path, input)) throw Error(out_path, "refusing to overwrite the input " + input);
}

namespace {
bool usd_layer_output = false;
}  // namespace

void take_layer_option(std::vector<std::string>& argv) {
  std::vector<std::string> out;
  for (const std::string& arg : argv) {
    const bool joined = arg.rfind("--layer=", 0) == 0;
    if (arg != "--layer" && !joined) {
      out.push_back(arg);
      continue;
    }
    usd_layer_output = true;
    out.push_back("-o");
    if (joined) out.push_back(arg.substr(8));
  }
  argv = std::move(out);
}

void save_and_warn(const Document& doc, const std::string& path, const SaveOptions& options) {
  SaveOptions with_layer = options;
  with_layer.usd_layer = options.usd_layer || usd_layer_output;
  for (const std::string& warning : save_document(doc, path, with_layer))
    std::fprintf(stderr, "sculptkit-cli: warning: %s\n", warning.c_str());
}

void write_edited_shape(const Document& doc, const Positions& shape, const std::string& out_path,
                        const SaveOptions& options) {
  if (lower_extension(out_path) == ".obj")
    write_obj_shape(doc, shape, out_path);
  else
    save_and_warn(doc, out_path, options);
}

SaveOptions painted_selection_options(Args& args, const std::string& spec) {
  SaveOptions options;
  const auto instances = args.value("--instances");
  if (instances && *instances != "split") throw UsageError("--instances takes 'split'");
  options.instances = instances ? GltfInstances::split : spec == "all" ? GltfInstances::first : GltfInstances::refuse;
  return options;
}

}  // namespace sk::cli
