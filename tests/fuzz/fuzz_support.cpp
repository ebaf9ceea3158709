#include "tests/fuzz/fuzz_support.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/base/error.h"
#include "core/io/io.h"

namespace sk::fuzz {
namespace {

const std::string& scratch_folder() {
  static const std::string folder = [] {
    // /dev/shm when present: creating and truncating files there costs microseconds, on an
    // overlay /tmp it can cost milliseconds per input.
    std::error_code ec;
    const std::filesystem::path base = std::filesystem::is_directory("/dev/shm", ec)
                                           ? std::filesystem::path("/dev/shm")
                                           : std::filesystem::temp_directory_path();
    const auto path = base / ("sculptkit-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
    return path.string();
  }();
  return folder;
}

}  // namespace

std::string write_scratch_file(const std::string& file_name, const uint8_t* data, size_t size) {
  const std::string path = scratch_folder() + "/" + file_name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) fail("cannot write scratch file " + path);
  return path;
}

void fail(const std::string& what) {
  std::fprintf(stderr, "sculptkit fuzz invariant broken: %s\n", what.c_str());
  std::abort();
}

void check_document(const Document& doc) {
  if (!doc.topology) fail("loaded document without topology");
  const Eigen::Index n = doc.topology->num_vertices();
  if (doc.rest.rows() != n) fail("rest rows differ from topology vertex count");
  if (!doc.rest.allFinite()) fail("rest shape has NaN/Inf coordinates");
  for (const Sculpt& sculpt : doc.sculpts) {
    const std::vector<int>& rows = sculpt.shape.moved_rows();
    if (sculpt.shape.vertex_count() != n) fail("sculpt '" + sculpt.name + "' has wrong row count");
    if (!std::is_sorted(rows.begin(), rows.end()) || std::adjacent_find(rows.begin(), rows.end()) != rows.end() ||
        (!rows.empty() && (rows.front() < 0 || rows.back() >= n)))
      fail("sculpt '" + sculpt.name + "' stores rows out of order or out of range");
    if (!sculpt.shape.moved_positions().allFinite()) fail("sculpt '" + sculpt.name + "' has NaN/Inf");
  }
  for (int v : doc.topology->face_vertices())
    if (v < 0 || v >= n) fail("face index out of range");
}

void check_load(const std::string& path, const std::string& name_fragment) {
  try {
    check_document(load_document(path));
  } catch (const Error& e) {
    if (std::string(e.what()).find(name_fragment) == std::string::npos)
      fail(std::string("error does not name the file: ") + e.what());
  } catch (const std::exception& e) {
    fail(std::string("non-sk::Error exception: ") + e.what());
  }
}

}  // namespace sk::fuzz
