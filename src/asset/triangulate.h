// Primitive modes -> triangle lists. The renderer draws only GL_TRIANGLES, so strips and fans are
// unrolled here with the winding the glTF spec gives ("Primitive" section, topology formulas).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gd::asset {

// glTF primitive modes.
constexpr int kModePoints = 0;
constexpr int kModeLines = 1;
constexpr int kModeLineLoop = 2;
constexpr int kModeLineStrip = 3;
constexpr int kModeTriangles = 4;
constexpr int kModeTriangleStrip = 5;
constexpr int kModeTriangleFan = 6;

// Triangles that `vertex_count` indices in `mode` make (0 for the point and line modes). Lets the
// caller check output caps before anything is allocated.
std::size_t triangle_count(int mode, std::size_t vertex_count);

// Indices of the triangles, 3 per triangle. TRIANGLES input must be a multiple of 3 long (Problem
// otherwise) and comes back as it is, without a copy; strips and fans shorter than 3 give no
// triangles.
std::vector<std::uint32_t> triangle_list(int mode, std::vector<std::uint32_t> indices);

}  // namespace gd::asset
