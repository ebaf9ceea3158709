// libFuzzer harness: the --select file:PATH parser. Any input either parses into weights in [0, 1]
// that survive format → parse unchanged, or throws sk::Error naming the source.
#include <cstdint>
#include <string>

#include "core/base/error.h"
#include "tests/fuzz/fuzz_support.h"
#include "core/mesh/selection.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  constexpr int kNumVertices = 1000;
  const std::string text(reinterpret_cast<const char*>(data), size);
  sk::VertexWeights weights;
  try {
    weights = sk::parse_selection_text(text, kNumVertices, "fuzz.sel");
  } catch (const sk::Error& e) {
    if (std::string(e.what()).rfind("fuzz.sel", 0) != 0) sk::fuzz::fail("error does not name the source");
    return 0;
  } catch (const std::exception& e) {
    sk::fuzz::fail(std::string("non-sk::Error exception: ") + e.what());
  }
  if (weights.size() != kNumVertices) sk::fuzz::fail("wrong weight count");
  if (!weights.allFinite() || weights.minCoeff() < 0 || weights.maxCoeff() > 1)
    sk::fuzz::fail("weight outside [0, 1]");
  const sk::VertexWeights again =
      sk::parse_selection_text(sk::format_selection_text(weights), kNumVertices, "again");
  if (again != weights) sk::fuzz::fail("format → parse changed the weights");
  return 0;
}
