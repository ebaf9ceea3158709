// libFuzzer harness: OBJ loading through sk::load_document. Every input either loads into a
// consistent, finite document or throws sk::Error naming the file; anything else aborts.
#include <cstdint>
#include <string>

#include "error.h"
#include "fuzz_support.h"
#include "io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = sk::fuzz::write_scratch_file("input.obj", data, size);
  try {
    sk::fuzz::check_document(sk::load_document(path));
  } catch (const sk::Error& e) {
    if (std::string(e.what()).find("input.obj") == std::string::npos)
      sk::fuzz::fail(std::string("error does not name the file: ") + e.what());
  } catch (const std::exception& e) {
    sk::fuzz::fail(std::string("non-sk::Error exception: ") + e.what());
  }
  return 0;
}
