// Strip: triangle i = (v[i], v[i + 1 + i%2], v[i + 2 - i%2]), so every other triangle is flipped
// back to the strip's winding. Fan: triangle i = (v[i + 1], v[i + 2], v[0]). Both from the glTF 2.0
// spec.
#include "asset/triangulate.h"

#include <string>

#include "asset/problem.h"

namespace gd::asset {

std::size_t triangle_count(int mode, std::size_t n) {
  switch (mode) {
    case kModeTriangles: return n / 3;
    case kModeTriangleStrip:
    case kModeTriangleFan: return n < 3 ? 0 : n - 2;
    default: return 0;
  }
}

std::vector<std::uint32_t> triangle_list(int mode, std::vector<std::uint32_t> v) {
  const std::size_t n = v.size();
  if (mode == kModeTriangles) {
    if (n % 3 != 0) {
      fail("TRIANGLES primitive has " + std::to_string(n) + " indices, not a multiple of 3");
    }
    return v;  // moved out: a large model's indices are not copied
  }
  std::vector<std::uint32_t> out;
  if (mode != kModeTriangleStrip && mode != kModeTriangleFan) return out;
  if (n < 3) return out;
  out.reserve((n - 2) * 3);
  for (std::size_t i = 0; i + 2 < n; ++i) {
    if (mode == kModeTriangleStrip) {
      const bool odd = (i % 2) != 0;
      out.push_back(v[i]);
      out.push_back(v[odd ? i + 2 : i + 1]);
      out.push_back(v[odd ? i + 1 : i + 2]);
    } else {
      out.push_back(v[i + 1]);
      out.push_back(v[i + 2]);
      out.push_back(v[0]);
    }
  }
  return out;
}

}  // namespace gd::asset
