// Checks on the raw glTF JSON, made before tinygltf sees the file.
//
// Why before: tinygltf 2.7 opens external files while it parses, decodes images from bufferViews
// without checking that the bufferView lies inside its buffer (a heap over-read), converts "extras"
// recursively (a deep nesting overflows the stack), and silently coerces bad values (an index of
// 4294967296 becomes 0, a fractional or string index becomes "absent", a negative byteOffset
// becomes 0). So the JSON is checked first, against the schema parts we rely on: nesting depth, the
// types and ranges of every index and size we use, array sizes, buffer/bufferView byte ranges, and
// every URI.
#pragma once

#include <cstddef>

namespace gd::asset {

struct PrescanInput {
  const char* json = nullptr;
  std::size_t size = 0;
  bool is_glb = false;
  std::size_t glb_bin_size = 0;  // 0 when the GLB has no BIN chunk
  bool external_files_allowed = false;
};

// Throws Problem with a one-line reason naming the JSON element, e.g.
// "bufferViews[1] (byteOffset 0, byteLength 4096) runs past the end of buffer 0 (840 bytes)".
void prescan_json(const PrescanInput& in);

// Throws Problem when the text nests arrays/objects deeper than kMaxJsonDepth. Exposed for the
// tests.
void check_json_depth(const char* text, std::size_t size);

}  // namespace gd::asset
