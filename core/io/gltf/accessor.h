// Validated reading of glTF accessors: bounds, strides, component types and sparse substitution
// are checked before any byte is read, so a malformed file gives an sk::Error, never a crash.
#pragma once
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace sk {

template <class Scalar>
struct AccessorData {
  int count = 0;
  int components = 0;          // 1 (SCALAR) … 4 (VEC4)
  std::vector<Scalar> values;  // count × components, row-major, dequantized when normalized
};
using AccessorValues = AccessorData<double>;

// Largest element count an accessor may declare (refused before allocating).
inline constexpr int64_t kMaxAccessorCount = int64_t{1} << 24;

// Inputs: model, accessor index, `where` for messages (the file). Output: the values with byte
// strides, interleaving, normalized integers and sparse substitution (tinygltf 2.7 only records
// sparse data) applied. Throws sk::Error(where, "accessor N: ...") on anything invalid.
AccessorValues read_accessor(const tinygltf::Model& model, int accessor, const std::string& where);

// A float accessor's elements, validated as read_accessor validates them: read in place from the
// model's buffer when the file stores plain floats (no copy of the file's bytes), else decoded
// once (normalized integers, sparse substitution). The model must outlive it and stay unchanged.
class FloatElements {
 public:
  FloatElements() = default;
  FloatElements(int count, int components, const unsigned char* first, size_t stride)
      : count_(count), components_(components), first_(first), stride_(stride) {}
  explicit FloatElements(AccessorData<float> decoded)
      : count_(decoded.count), components_(decoded.components), decoded_(std::move(decoded.values)) {}

  int count() const { return count_; }
  int components() const { return components_; }
  // Element i's components into out[0 … components−1].
  void get(int i, float* out) const {
    if (first_) std::memcpy(out, first_ + static_cast<size_t>(i) * stride_, sizeof(float) * components_);
    else std::memcpy(out, decoded_.data() + static_cast<size_t>(i) * components_, sizeof(float) * components_);
  }

 private:
  int count_ = 0, components_ = 0;
  const unsigned char* first_ = nullptr;  // in the model's buffer, `stride_` bytes apart
  size_t stride_ = 0;
  std::vector<float> decoded_;
};

// Same checks and errors as read_accessor, for an accessor whose values are float vertex data
// (POSITION, morph targets): a plain float accessor is not copied.
FloatElements read_float_accessor(const tinygltf::Model& model, int accessor, const std::string& where);

// Same for an index accessor (SCALAR unsigned byte/short/int), each value < vertex_count.
std::vector<uint32_t> read_indices(const tinygltf::Model& model, int accessor, int vertex_count,
                                   const std::string& where);

}  // namespace sk
