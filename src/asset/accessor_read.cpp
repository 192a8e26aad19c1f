// See accessor_read.h. Data is copied out with memcpy, so misaligned offsets (which the spec
// forbids but some exporters write) are read correctly instead of being undefined behaviour.
#include "asset/accessor_read.h"

#include <algorithm>
#include <cstring>
#include <limits>

#include "asset/limits.h"
#include "asset/problem.h"

namespace gd::asset {

namespace {

std::string name(int index) { return "accessor " + std::to_string(index); }

int component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
  }
}

// Matrix columns start on 4-byte boundaries (spec, "Data Alignment"): a MAT3 of bytes is 3 columns
// of 3 bytes + 1 padding byte = 12 bytes.
std::size_t element_bytes(int type, std::size_t comp) {
  std::size_t rows = 0;
  if (type == TINYGLTF_TYPE_MAT2) rows = 2;
  if (type == TINYGLTF_TYPE_MAT3) rows = 3;
  if (type == TINYGLTF_TYPE_MAT4) rows = 4;
  if (rows == 0) return static_cast<std::size_t>(component_count(type)) * comp;
  const std::size_t column = (rows * comp + 3) / 4 * 4;
  return rows * column;
}

const char* type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "?";
  }
}

const char* component_name(int ct) {
  switch (ct) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
    default: return "?";
  }
}

// Component c of element i, widened to double (exact for every type).
double raw_component(const AccessorView& v, std::size_t i, int c) {
  if (v.data == nullptr) return 0.0;
  const unsigned char* p =
      v.data + i * v.stride + static_cast<std::size_t>(c) * component_size(v.component_type);
  switch (v.component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      std::int8_t x;
      std::memcpy(&x, p, 1);
      return x;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return p[0];
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t x;
      std::memcpy(&x, p, 2);
      return x;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t x;
      std::memcpy(&x, p, 2);
      return x;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t x;
      std::memcpy(&x, p, 4);
      return x;
    }
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float x;
      std::memcpy(&x, p, 4);
      return x;
    }
    default: return 0.0;
  }
}

}  // namespace

bool checked_add(std::size_t a, std::size_t b, std::size_t* out) {
  if (a > std::numeric_limits<std::size_t>::max() - b) return false;
  *out = a + b;
  return true;
}

bool checked_mul(std::size_t a, std::size_t b, std::size_t* out) {
  if (a != 0 && b > std::numeric_limits<std::size_t>::max() / a) return false;
  *out = a * b;
  return true;
}

std::size_t component_size(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;  // INT and DOUBLE are tinygltf extensions, not glTF 2.0 accessor types
  }
}

std::string describe_format(const AccessorView& v) {
  return std::string(type_name(v.type)) + " of " + component_name(v.component_type) +
         (v.normalized ? " (normalized)" : "");
}

AccessorView view_accessor(const tinygltf::Model& model, int index) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
    fail(name(index) + " does not exist (" + std::to_string(model.accessors.size()) +
         " accessors)");
  }
  const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
  AccessorView v;
  v.index = index;
  v.component_type = a.componentType;
  v.type = a.type;
  v.normalized = a.normalized;
  v.components = component_count(a.type);
  const std::size_t comp = component_size(a.componentType);
  if (comp == 0)
    fail(name(index) + ": componentType " + std::to_string(a.componentType) + " is not valid");
  if (v.components == 0) fail(name(index) + ": unknown type " + std::to_string(a.type));
  if (a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                       a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
    fail(name(index) + ": " + component_name(a.componentType) + " data cannot be normalized");
  }
  if (a.sparse.isSparse) fail(name(index) + " is sparse; sparse accessors are not supported");
  if (a.count == 0) fail(name(index) + " has count 0");
  if (a.count > kMaxAccessorCount) {
    fail(name(index) + " count " + std::to_string(a.count) + " is over the limit " +
         std::to_string(kMaxAccessorCount));
  }
  v.count = a.count;
  v.element_size = element_bytes(a.type, comp);
  if (a.bufferView < 0) {
    // Spec: an accessor without a bufferView reads as zeros.
    v.stride = v.element_size;
    return v;
  }
  if (static_cast<std::size_t>(a.bufferView) >= model.bufferViews.size()) {
    fail(name(index) + ": bufferView " + std::to_string(a.bufferView) + " does not exist");
  }
  const tinygltf::BufferView& bv = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
  if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= model.buffers.size()) {
    fail("bufferView " + std::to_string(a.bufferView) + ": buffer " + std::to_string(bv.buffer) +
         " does not exist");
  }
  const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(bv.buffer)].data;
  std::size_t view_end = 0;
  if (!checked_add(bv.byteOffset, bv.byteLength, &view_end) || view_end > data.size()) {
    fail("bufferView " + std::to_string(a.bufferView) + " (byteOffset " +
         std::to_string(bv.byteOffset) + ", byteLength " + std::to_string(bv.byteLength) +
         ") runs past the end of buffer " + std::to_string(bv.buffer) + " (" +
         std::to_string(data.size()) + " bytes)");
  }
  v.stride = bv.byteStride == 0 ? v.element_size : bv.byteStride;
  if (v.stride < v.element_size) {
    fail(name(index) + ": byteStride " + std::to_string(v.stride) + " of bufferView " +
         std::to_string(a.bufferView) + " is smaller than one " + describe_format(v) +
         " element (" + std::to_string(v.element_size) + " bytes)");
  }
  // Last byte used: byteOffset + (count - 1) * stride + element_size, every step checked.
  std::size_t span = 0, end = 0;
  if (!checked_mul(v.count - 1, v.stride, &span) || !checked_add(span, v.element_size, &span) ||
      !checked_add(span, a.byteOffset, &end) || end > bv.byteLength) {
    fail(name(index) + " (byteOffset " + std::to_string(a.byteOffset) + ", count " +
         std::to_string(v.count) + ", stride " + std::to_string(v.stride) +
         ") runs past the end of bufferView " + std::to_string(a.bufferView) + " (" +
         std::to_string(bv.byteLength) + " bytes)");
  }
  v.data = data.data() + bv.byteOffset + a.byteOffset;
  return v;
}

void read_floats(const AccessorView& v, std::size_t i, float* out, int n) {
  for (int c = 0; c < n; ++c) {
    const double x = raw_component(v, i, c);
    double y = x;
    if (v.normalized) {
      switch (v.component_type) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: y = x / 255.0; break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: y = x / 65535.0; break;
        case TINYGLTF_COMPONENT_TYPE_BYTE: y = std::max(x / 127.0, -1.0); break;
        case TINYGLTF_COMPONENT_TYPE_SHORT: y = std::max(x / 32767.0, -1.0); break;
        default: break;
      }
    }
    out[c] = static_cast<float>(y);
  }
}

std::uint32_t read_index(const AccessorView& v, std::size_t i) {
  return static_cast<std::uint32_t>(raw_component(v, i, 0));
}

}  // namespace gd::asset
