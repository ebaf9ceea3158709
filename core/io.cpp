// PLACEHOLDER owned by the IO helper: replace this whole file.
#include "io.h"

#include "error.h"

namespace sk {
Document load_document(const std::string& path) { throw Error(path, "IO not implemented yet"); }
void save_document(const Document&, const std::string& path, const SaveOptions&) {
  throw Error(path, "IO not implemented yet");
}
void write_obj_shape(const Document&, const Positions&, const std::string& path) {
  throw Error(path, "IO not implemented yet");
}
}  // namespace sk
