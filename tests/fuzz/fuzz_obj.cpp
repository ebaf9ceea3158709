// libFuzzer harness: OBJ loading through sk::load_document. Every input either loads into a
// consistent, finite document or throws sk::Error naming the file; anything else aborts.
#include <cstdint>
#include <string>

#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = sk::fuzz::write_scratch_file("input.obj", data, size);
  sk::fuzz::check_load(path, "input.obj");
  return 0;
}
