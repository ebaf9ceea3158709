#include "core/io/gltf/accessor.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/base/error.h"

namespace sk {
namespace {

int component_size(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

int component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;  // matrices are never vertex data we read
  }
}

template <typename T>
T load(const unsigned char* p) {
  T value;
  std::memcpy(&value, p, sizeof value);
  return value;
}

double decode(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return load<float>(p);
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      double v = load<int8_t>(p);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      double v = load<uint8_t>(p);
      return normalized ? v / 255.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      double v = load<int16_t>(p);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      double v = load<uint16_t>(p);
      return normalized ? v / 65535.0 : v;
    }
    default: {
      double v = load<uint32_t>(p);
      return normalized ? v / 4294967295.0 : v;
    }
  }
}

// A validated byte range of one buffer view: `count` elements of `element_size` bytes, `stride`
// apart, starting `offset` bytes into the view.
struct ByteRange {
  const unsigned char* first = nullptr;
  size_t stride = 0;
};

ByteRange check_view(const tinygltf::Model& model, int view_index, size_t offset, int64_t count,
                     size_t element_size, bool allow_stride, const std::string& what,
                     const std::string& where) {
  if (view_index < 0 || view_index >= static_cast<int>(model.bufferViews.size()))
    throw Error(where, what + "refers to missing bufferView " + std::to_string(view_index));
  const tinygltf::BufferView& view = model.bufferViews[view_index];
  const std::string view_name = "bufferView " + std::to_string(view_index) + " ";
  if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size()))
    throw Error(where, view_name + "refers to missing buffer " + std::to_string(view.buffer));
  const std::vector<unsigned char>& data = model.buffers[view.buffer].data;
  if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
    throw Error(where, view_name + "runs past the end of buffer " + std::to_string(view.buffer) +
                           " (" + std::to_string(data.size()) + " bytes)");
  size_t stride = element_size;
  if (view.byteStride != 0) {
    if (!allow_stride) throw Error(where, what + "uses a strided bufferView");
    if (view.byteStride < element_size || view.byteStride > 252)
      throw Error(where, view_name + "byteStride " + std::to_string(view.byteStride) +
                             " is invalid for " + std::to_string(element_size) + "-byte elements");
    stride = view.byteStride;
  }
  const size_t needed = count == 0 ? 0 : (static_cast<size_t>(count) - 1) * stride + element_size;
  if (offset > view.byteLength || needed > view.byteLength - offset)
    throw Error(where, what + "needs " + std::to_string(needed) + " bytes at offset " +
                           std::to_string(offset) + " but " + view_name + "has " +
                           std::to_string(view.byteLength));
  return {data.data() + view.byteOffset + offset, stride};
}

template <class Scalar>
void apply_sparse(const tinygltf::Model& model, const tinygltf::Accessor& accessor, int components,
                  size_t element_size, AccessorData<Scalar>& out, const std::string& what,
                  const std::string& where) {
  const auto& sparse = accessor.sparse;
  if (sparse.count <= 0 || static_cast<size_t>(sparse.count) > accessor.count)
    throw Error(where, what + "sparse count " + std::to_string(sparse.count) + " is invalid");
  const int index_size = component_size(sparse.indices.componentType);
  if (index_size == 0 || sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
      sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT ||
      sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
    throw Error(where, what + "sparse indices have an invalid component type");
  ByteRange indices = check_view(model, sparse.indices.bufferView, sparse.indices.byteOffset,
                                 sparse.count, index_size, false, what + "sparse indices ", where);
  ByteRange values = check_view(model, sparse.values.bufferView, sparse.values.byteOffset,
                                sparse.count, element_size, false, what + "sparse values ", where);
  const int component_bytes = component_size(accessor.componentType);
  int64_t previous = -1;
  for (int k = 0; k < sparse.count; ++k) {
    const int64_t index = static_cast<int64_t>(
        decode(indices.first + k * index_size, sparse.indices.componentType, false));
    if (index <= previous || index >= static_cast<int64_t>(accessor.count))
      throw Error(where, what + "sparse index " + std::to_string(index) +
                             " is out of range or not increasing");
    previous = index;
    for (int c = 0; c < components; ++c)
      out.values[index * components + c] = static_cast<Scalar>(
          decode(values.first + k * element_size + c * component_bytes, accessor.componentType,
                 accessor.normalized));
  }
}

// An accessor that passed the checks every read makes first, with its element layout.
struct CheckedAccessor {
  const tinygltf::Accessor& accessor;
  std::string what;  // "accessor N ", for messages
  int component_bytes = 0, components = 0;
  size_t element_size = 0;
};

CheckedAccessor check_accessor(const tinygltf::Model& model, int index, const std::string& where) {
  if (index < 0 || index >= static_cast<int>(model.accessors.size()))
    throw Error(where, "missing accessor " + std::to_string(index));
  CheckedAccessor checked{model.accessors[index], "accessor " + std::to_string(index) + " "};
  const tinygltf::Accessor& accessor = checked.accessor;
  checked.component_bytes = component_size(accessor.componentType);
  checked.components = component_count(accessor.type);
  if (checked.component_bytes == 0) throw Error(where, checked.what + "has an invalid component type");
  if (checked.components == 0) throw Error(where, checked.what + "has an unsupported type for vertex data");
  if (accessor.count == 0 || accessor.count > static_cast<size_t>(kMaxAccessorCount))
    throw Error(where, checked.what + "declares an invalid element count " + std::to_string(accessor.count));
  checked.element_size = static_cast<size_t>(checked.component_bytes) * checked.components;
  return checked;
}

ByteRange check_accessor_view(const tinygltf::Model& model, const CheckedAccessor& a, const std::string& where) {
  return check_view(model, a.accessor.bufferView, a.accessor.byteOffset, a.accessor.count, a.element_size, true,
                    a.what, where);
}

template <class Scalar>
AccessorData<Scalar> decode_accessor(const tinygltf::Model& model, const CheckedAccessor& a, const std::string& where) {
  const tinygltf::Accessor& accessor = a.accessor;
  AccessorData<Scalar> out;
  out.count = static_cast<int>(accessor.count);
  out.components = a.components;
  out.values.assign(static_cast<size_t>(accessor.count) * a.components, Scalar{0});
  if (accessor.bufferView >= 0) {
    const ByteRange range = check_accessor_view(model, a, where);
    for (size_t i = 0; i < accessor.count; ++i)
      for (int c = 0; c < a.components; ++c)
        out.values[i * a.components + c] = static_cast<Scalar>(
            decode(range.first + i * range.stride + c * a.component_bytes, accessor.componentType, accessor.normalized));
  } else if (!accessor.sparse.isSparse) {
    throw Error(where, a.what + "has neither a bufferView nor sparse data");
  }
  if (accessor.sparse.isSparse)
    apply_sparse(model, accessor, a.components, a.element_size, out, a.what, where);
  for (Scalar v : out.values)
    if (!std::isfinite(v)) throw Error(where, a.what + "contains a non-finite value");
  return out;
}

// True when every float of `count` elements of `components` floats, `stride` bytes apart, is finite
// (a float is not when all its exponent bits are set).
bool all_finite(const unsigned char* first, size_t stride, size_t count, int components) {
  bool finite = true;
  for (size_t i = 0; i < count; ++i)
    for (int c = 0; c < components; ++c) {
      uint32_t bits;
      std::memcpy(&bits, first + i * stride + c * sizeof(float), sizeof bits);
      finite &= (bits & 0x7f800000u) != 0x7f800000u;
    }
  return finite;
}

}  // namespace

AccessorValues read_accessor(const tinygltf::Model& model, int index, const std::string& where) {
  return decode_accessor<double>(model, check_accessor(model, index, where), where);
}

FloatElements read_float_accessor(const tinygltf::Model& model, int index, const std::string& where) {
  const CheckedAccessor a = check_accessor(model, index, where);
  if (a.accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || a.accessor.bufferView < 0 || a.accessor.sparse.isSparse)
    return FloatElements(decode_accessor<float>(model, a, where));
  const ByteRange range = check_accessor_view(model, a, where);
  if (!all_finite(range.first, range.stride, a.accessor.count, a.components))
    throw Error(where, a.what + "contains a non-finite value");
  return FloatElements(static_cast<int>(a.accessor.count), a.components, range.first, range.stride);
}

std::vector<uint32_t> read_indices(const tinygltf::Model& model, int accessor, int vertex_count,
                                   const std::string& where) {
  const AccessorValues values = read_accessor(model, accessor, where);
  const tinygltf::Accessor& a = model.accessors[accessor];
  const std::string what = "index accessor " + std::to_string(accessor) + " ";
  if (values.components != 1 || a.normalized ||
      (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
       a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
       a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
    throw Error(where, what + "must be SCALAR unsigned byte, short or int");
  std::vector<uint32_t> indices(values.values.size());
  for (size_t i = 0; i < indices.size(); ++i) {
    if (values.values[i] >= vertex_count)
      throw Error(where, what + "uses vertex " + std::to_string(static_cast<int64_t>(values.values[i])) +
                             " but the primitive has " + std::to_string(vertex_count) + " vertices");
    indices[i] = static_cast<uint32_t>(values.values[i]);
  }
  return indices;
}

}  // namespace sk
