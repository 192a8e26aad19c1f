// Bounds-checked access to glTF accessors.
//
// view_accessor() checks one accessor against its bufferView and buffer with overflow-safe size_t
// arithmetic (every add and multiply is checked before it is done) and returns a view whose every
// element lies inside the buffer's real data. The read functions then need no further checks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <tiny_gltf.h>

namespace gd::asset {

struct AccessorView {
  int index = -1;                       // accessor index, for messages
  const unsigned char* data = nullptr;  // first element; nullptr: no bufferView, all elements zero
  std::size_t count = 0;
  std::size_t stride = 0;        // bytes from one element to the next
  std::size_t element_size = 0;  // bytes of one element
  int component_type = 0;        // TINYGLTF_COMPONENT_TYPE_*
  int components = 0;            // 1 (SCALAR) .. 16 (MAT4)
  int type = 0;                  // TINYGLTF_TYPE_*
  bool normalized = false;
};

// Bytes of one component (1, 2 or 4), or 0 for a componentType glTF 2.0 does not allow.
std::size_t component_size(int component_type);

// Checks accessor `index` of the model and returns its view. Throws Problem.
AccessorView view_accessor(const tinygltf::Model& model, int index);

// "VEC3 of FLOAT" etc., for messages.
std::string describe_format(const AccessorView& v);

// Reads element i (< v.count) as `n` floats (n <= components). Integer components are converted as
// glTF says for normalized data (u8 / 255, u16 / 65535, s8 / 127 and s16 / 32767 clamped to -1)
// when v.normalized, and as plain numbers otherwise.
void read_floats(const AccessorView& v, std::size_t i, float* out, int n);

// Reads element i (< v.count) of an unsigned SCALAR accessor (indices).
std::uint32_t read_index(const AccessorView& v, std::size_t i);

// Overflow-checked size_t arithmetic: false when the result would not fit.
bool checked_add(std::size_t a, std::size_t b, std::size_t* out);
bool checked_mul(std::size_t a, std::size_t b, std::size_t* out);

}  // namespace gd::asset
