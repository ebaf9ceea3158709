// Validated reading of glTF accessors: bounds, strides, component types and sparse substitution
// are checked before any byte is read, so a malformed file gives an sk::Error, never a crash.
#pragma once
#include <cstdint>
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
// Each value rounded to float, as a float attribute (POSITION, morph targets) holds it exactly.
using FloatAccessorValues = AccessorData<float>;

// Largest element count an accessor may declare (refused before allocating).
inline constexpr int64_t kMaxAccessorCount = int64_t{1} << 24;

// Inputs: model, accessor index, `where` for messages (the file). Output: the values with byte
// strides, interleaving, normalized integers and sparse substitution (tinygltf 2.7 only records
// sparse data) applied. Throws sk::Error(where, "accessor N: ...") on anything invalid.
AccessorValues read_accessor(const tinygltf::Model& model, int accessor, const std::string& where);
// Same, stored as float: half the memory and no double copy for the float data of vertex attributes.
FloatAccessorValues read_float_accessor(const tinygltf::Model& model, int accessor, const std::string& where);

// Same for an index accessor (SCALAR unsigned byte/short/int), each value < vertex_count.
std::vector<uint32_t> read_indices(const tinygltf::Model& model, int accessor, int vertex_count,
                                   const std::string& where);

}  // namespace sk
