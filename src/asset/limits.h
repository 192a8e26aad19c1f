// Caps on what the loader accepts. A glTF file is untrusted input: every size in it is a number an
// attacker picks, so each one is bounded before it is used to allocate or to index. The values are
// generous for a teaching demo (the sample models are a few kilobytes) and small enough that the
// worst accepted file still fits in the memory of a lecturer's laptop.
#pragma once

#include <cstddef>

namespace gd::asset {

// Largest model file read into memory. A .gltf with base64 buffers is about 4/3 of its binary data,
// so this leaves room for kMaxBufferBytes of embedded data. It must stay below 2 GiB: tinygltf
// takes sizes as `unsigned int` and passes image sizes on as `int`.
constexpr std::size_t kMaxFileBytes = std::size_t{768} << 20;  // 768 MiB

// All buffers together (after base64 decoding), and so also the largest external file (.bin or
// image) the confined filesystem callbacks will read.
constexpr std::size_t kMaxBufferBytes = std::size_t{512} << 20;  // 512 MiB

// Elements in one accessor. Checked before any multiplication with the stride, so count * stride
// (stride <= 252) can never overflow a size_t.
constexpr std::size_t kMaxAccessorCount = 10'000'000;

// Output size, after instancing (a mesh used by several nodes is copied per node) and after flat
// normals split shared vertices. 10^7 vertices of gd::Vertex (48 bytes) is 480 MB.
constexpr std::size_t kMaxTotalVertices = 10'000'000;
// 3 indices per triangle: 10^7 triangles, 120 MB.
constexpr std::size_t kMaxTotalIndices = 30'000'000;
// Output primitives (mesh primitives times the nodes that use them).
constexpr std::size_t kMaxTotalPrimitives = 65'536;

// Nodes in the file, and the deepest parent-child chain we follow. The walk is iterative, so depth
// is not a stack risk; the cap says "this is not a sensible scene" long before it costs anything.
constexpr std::size_t kMaxNodes = 4096;
constexpr std::size_t kMaxNodeDepth = 1024;

// Entries in any other top-level array (meshes, accessors, bufferViews, materials, ...).
constexpr std::size_t kMaxArrayEntries = 65'536;
constexpr std::size_t kMaxBuffers = 1024;
constexpr std::size_t kMaxImages = 1024;

// Width and height of one image, and the decoded RGBA8 bytes of all images together (one image at
// the largest size is exactly 1 GiB). Checked from the image header before stb_image allocates
// anything.
constexpr int kMaxImageDim = 16384;
constexpr std::size_t kMaxTotalImageBytes = std::size_t{1} << 30;  // 1 GiB

// JSON nesting. glTF itself nests about 6 deep; "extras" may nest more. tinygltf converts extras
// and extensions with a recursive function, so an unbounded depth would overflow its stack.
constexpr int kMaxJsonDepth = 64;

}  // namespace gd::asset
