#include "app/ui/split_prompt.h"

namespace sk::ui {

namespace {

std::string question(const InstanceConflictError& e) {
  std::string nodes;
  for (const std::string& n : e.nodes) nodes += (nodes.empty() ? "" : " and ") + n;
  return "Mesh '" + e.mesh + "' is shared by " + nodes + ", which the edit changes differently in '" + e.shape +
         "'. Split the instances (each edited one gets its own mesh) or cancel?";
}

}  // namespace

std::optional<std::vector<std::string>> SplitPrompt::save(const Document& doc, const std::string& path,
                                                          SaveOptions options) {
  pending_.reset();
  options.instances = GltfInstances::refuse;
  try {
    return save_document(doc, path, options);
  } catch (const InstanceConflictError& e) {
    pending_ = PendingSave{path, options, question(e)};
    return std::nullopt;
  }
}

std::optional<std::vector<std::string>> SplitPrompt::resolve(SplitChoice choice, const Document& doc) {
  std::optional<PendingSave> pending = std::move(pending_);
  pending_.reset();
  if (!pending || choice == SplitChoice::cancel) return std::nullopt;
  pending->options.instances = GltfInstances::split;
  return save_document(doc, pending->path, pending->options);
}

}  // namespace sk::ui
