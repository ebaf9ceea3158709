// "Split instances?" logic for Save/Export: a painted edit that moves two instances of one shared
// glTF mesh differently is not written as one of them. save() writes with
// GltfInstances::refuse; on that refusal the prompt opens, naming the mesh, the nodes and the
// shape, and resolve() either writes with GltfInstances::split or cancels (nothing written).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/io/io.h"

namespace sk::ui {

enum class SplitChoice { split, cancel };

// A save waiting for the user's answer.
struct PendingSave {
  std::string path;
  SaveOptions options;
  std::string question;  // one line naming the mesh, the nodes and the shape
};

class SplitPrompt {
 public:
  // Writes `doc` to `path` (options.instances set to refuse). Returns the warnings when written;
  // nothing when the write was refused for instances edited differently (the prompt opens). Any
  // other failure throws sk::Error as save_document does.
  std::optional<std::vector<std::string>> save(const Document& doc, const std::string& path, SaveOptions options);
  bool open() const { return pending_.has_value(); }
  const std::optional<PendingSave>& pending() const { return pending_; }
  // split: writes the pending save with each differently edited instance as its own mesh and
  // returns its warnings; cancel: writes nothing, returns nothing. Closes the prompt either way.
  std::optional<std::vector<std::string>> resolve(SplitChoice choice, const Document& doc);

 private:
  std::optional<PendingSave> pending_;
};

}  // namespace sk::ui
