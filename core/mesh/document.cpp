#include "core/mesh/document.h"

namespace sk {

int Document::find_sculpt(const std::string& name) const {
  for (size_t i = 0; i < sculpts.size(); ++i)
    if (sculpts[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace sk
