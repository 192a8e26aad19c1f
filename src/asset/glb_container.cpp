// GLB layout (glTF 2.0 spec, "Binary glTF Layout"): little-endian uint32 magic, version, length;
// then chunks of uint32 chunkLength, uint32 chunkType, chunkLength bytes of data, each 4-byte
// aligned. The first chunk must be JSON; a BIN chunk, if any, must be the second. All arithmetic is
// done in 64 bits on values read from the file, and every offset is compared with the real data
// size before use.
#include "asset/glb_container.h"

#include <cstdint>
#include <cstdio>
#include <string>

#include "asset/problem.h"

namespace gd::asset {

namespace {

constexpr std::uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kChunkBin = 0x004E4942;   // "BIN\0"
constexpr std::uint64_t kHeaderBytes = 12;
constexpr std::uint64_t kChunkHeaderBytes = 8;

std::uint32_t read_u32le(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

std::string chunk_name(std::uint32_t type) {
  if (type == kChunkJson) return "JSON";
  if (type == kChunkBin) return "BIN";
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", static_cast<unsigned>(type));
  return buf;
}

}  // namespace

bool has_glb_magic(const unsigned char* data, std::size_t size) {
  return data != nullptr && size >= 4 && data[0] == 'g' && data[1] == 'l' && data[2] == 'T' &&
         data[3] == 'F';
}

GlbChunks parse_glb(const unsigned char* data, std::size_t size) {
  const std::uint64_t have = size;
  if (have < kHeaderBytes) {
    fail("truncated GLB: " + std::to_string(have) + " bytes, the header alone needs 12");
  }
  const std::uint32_t version = read_u32le(data + 4);
  const std::uint64_t length = read_u32le(data + 8);
  if (version != 2) fail("GLB version " + std::to_string(version) + " is not supported (only 2)");
  if (length > have) {
    fail("truncated GLB: the header says " + std::to_string(length) + " bytes, the file has " +
         std::to_string(have));
  }
  if (length < have) {
    fail("GLB length mismatch: the header says " + std::to_string(length) +
         " bytes, the file has " + std::to_string(have));
  }
  GlbChunks out;
  std::uint64_t offset = kHeaderBytes;
  for (int index = 0; offset < length; ++index) {
    if (length - offset < kChunkHeaderBytes) {
      fail("truncated GLB: chunk " + std::to_string(index) + " header at byte " +
           std::to_string(offset) + " is cut off");
    }
    const std::uint64_t chunk_length = read_u32le(data + offset);
    const std::uint32_t type = read_u32le(data + offset + 4);
    const std::uint64_t body = offset + kChunkHeaderBytes;
    if (chunk_length > length - body) {
      fail("truncated GLB: chunk " + std::to_string(index) + " (" + chunk_name(type) + ") says " +
           std::to_string(chunk_length) + " bytes, only " + std::to_string(length - body) +
           " remain");
    }
    if (chunk_length % 4 != 0) {
      fail("GLB chunk " + std::to_string(index) + " (" + chunk_name(type) + ") length " +
           std::to_string(chunk_length) + " is not a multiple of 4");
    }
    if (index == 0) {
      if (type != kChunkJson) fail("the first GLB chunk is " + chunk_name(type) + ", not JSON");
      if (chunk_length == 0) fail("the GLB JSON chunk is empty");
      out.json = data + body;
      out.json_size = static_cast<std::size_t>(chunk_length);
    } else if (type == kChunkJson) {
      fail("GLB has more than one JSON chunk");
    } else if (type == kChunkBin) {
      if (index != 1) fail("the GLB BIN chunk must be the second chunk");
      if (chunk_length == 0) fail("the GLB BIN chunk is empty");
      out.bin = data + body;
      out.bin_size = static_cast<std::size_t>(chunk_length);
    } else if (index == 1) {
      // The spec says to skip unknown chunks, but tinygltf 2.7 fails on any second chunk that is
      // not BIN; say so plainly instead of passing on its "Invalid type for chunk1 data".
      fail("the second GLB chunk is " + chunk_name(type) + "; only BIN is supported there");
    }
    offset = body + chunk_length;
  }
  if (out.json == nullptr) fail("GLB has no JSON chunk");
  return out;
}

}  // namespace gd::asset
