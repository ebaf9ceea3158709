// libFuzzer harness: OBJ loading through sk::load_document. Every input either loads into a
// consistent, finite document or throws sk::Error naming the file; anything else aborts.
// The input is also read as a sculpt file (sk::read_obj_shape): of its own rest, where the
// positions-only read must give the full reader's positions bit for bit, and of a fixed quad,
// where it must give 4 finite rows or throw sk::Error naming the file.
#include <cstdint>
#include <cstring>
#include <string>

#include "core/base/error.h"
#include "core/io/obj.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

const sk::TopologyPtr& quad() {
  static const sk::TopologyPtr topology = std::make_shared<sk::Topology>(4, std::vector<std::vector<int>>{{0, 1, 2, 3}});
  return topology;
}

void check_shape_read(const std::string& path) {
  try {
    const sk::Document rest = sk::read_obj(path);
    const sk::Positions x = sk::read_obj_shape(path, rest.topology, path);
    if (x.rows() != rest.rest.rows() ||
        std::memcmp(x.data(), rest.rest.data(), sizeof(double) * static_cast<size_t>(x.size())) != 0)
      sk::fuzz::fail("read_obj_shape differs from read_obj on the file's own faces");
  } catch (const sk::Error&) {
  }
  try {
    const sk::Positions x = sk::read_obj_shape(path, quad(), "quad");
    if (x.rows() != 4 || !x.allFinite()) sk::fuzz::fail("read_obj_shape of a quad: wrong or non-finite rows");
  } catch (const sk::Error& e) {
    if (std::string(e.what()).find("input.obj") == std::string::npos)
      sk::fuzz::fail(std::string("error does not name the file: ") + e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = sk::fuzz::write_scratch_file("input.obj", data, size);
  sk::fuzz::check_load(path, "input.obj");
  check_shape_read(path);
  return 0;
}
