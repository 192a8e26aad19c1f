// The binary glTF container (.glb): a 12-byte header, a JSON chunk, an optional BIN chunk.
#pragma once

#include <cstddef>

namespace gd::asset {

struct GlbChunks {
  const unsigned char* json = nullptr;
  std::size_t json_size = 0;
  const unsigned char* bin = nullptr;  // nullptr when the file has no BIN chunk
  std::size_t bin_size = 0;
};

// True when the data starts with the GLB magic "glTF".
bool has_glb_magic(const unsigned char* data, std::size_t size);

// Checks the header and every chunk header against the real size of the data (tinygltf checks only
// part of this and accepts trailing bytes), and returns where the chunks are. Throws Problem.
GlbChunks parse_glb(const unsigned char* data, std::size_t size);

}  // namespace gd::asset
