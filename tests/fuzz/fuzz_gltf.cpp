// libFuzzer harness: glTF/GLB loading (tinygltf parse, accessor decoding, weld, quad recovery)
// through sk::load_document. Inputs starting with the GLB magic are written as input.glb, others
// as input.gltf; a small buffer file buffer.bin sits next to them so external URIs resolve.
// Every input either loads into a consistent, finite document or throws sk::Error naming the file.
#include <cstdint>
#include <cstring>
#include <string>

#include "tests/fuzz/fuzz_support.h"

namespace {

std::string prepare_input(const uint8_t* data, size_t size) {
  static const bool buffer_written = [] {
    uint8_t bytes[288];
    for (size_t i = 0; i < sizeof(bytes); ++i) bytes[i] = static_cast<uint8_t>(i * 37);
    sk::fuzz::write_scratch_file("buffer.bin", bytes, sizeof(bytes));
    return true;
  }();
  (void)buffer_written;
  const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  return sk::fuzz::write_scratch_file(binary ? "input.glb" : "input.gltf", data, size);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = prepare_input(data, size);
  sk::fuzz::check_load(path, "input.gl");
  return 0;
}
