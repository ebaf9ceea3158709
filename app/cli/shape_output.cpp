#include "app/cli/shape_output.h"

#include <cstdio>

#include "core/base/atomic_file.h"
#include "core/base/error.h"
#include "core/io/io.h"

namespace sk::cli {

Positions& chosen_shape(Document& doc, const std::optional<std::string>& sculpt_name,
                        const std::string& path) {
  if (!sculpt_name) return doc.rest;
  const int index = doc.find_sculpt(*sculpt_name);
  if (index < 0) throw Error(path, "has no sculpt named '" + *sculpt_name + "'");
  return doc.sculpts[static_cast<size_t>(index)].positions;
}

void refuse_to_overwrite(const std::string& out_path, const std::vector<std::string>& inputs) {
  for (const auto& input : inputs)
    if (same_file(out_path, input)) throw Error(out_path, "refusing to overwrite the input " + input);
}

void save_and_warn(const Document& doc, const std::string& path, const SaveOptions& options) {
  for (const std::string& warning : save_document(doc, path, options))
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
