// Image decoding for tinygltf, replacing its built-in stb_image callback.
//
// tinygltf 2.7's own callback computes the decoded size as `int w * h * comp` (overflows for large
// images), lets stb_image allocate whatever the header claims before any limit applies, hands every
// format stb_image knows (PSD, HDR, PIC, GIF, ...) to the decoder, and can return 16-bit
// or 1..3-channel data. Ours accepts only PNG and JPEG (the glTF core image formats, recognised by
// their magic bytes), reads the size from the header first and refuses anything over kMaxImageDim
// or the total budget, and always returns 8-bit RGBA, rows top to bottom.
//
// Rows come out top to bottom only while stb_image's vertical-flip-on-load flag is off (its
// default). Debian's stb is one shared libstb for the whole process, so that flag is process-wide:
// nothing in the program may call stbi_set_flip_vertically_on_load(1).
// (stbi_flip_vertically_on_write, for PNG output, is a separate flag and is fine.)
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace gd::asset {

struct ImageBudget {
  std::size_t decoded_bytes = 0;  // RGBA8 bytes decoded so far, against kMaxTotalImageBytes
};

// tinygltf::LoadImageDataFunction; user_data is an ImageBudget*.
bool decode_image_rgba8(tinygltf::Image* image, int image_index, std::string* err,
                        std::string* warn, int required_width, int required_height,
                        const unsigned char* bytes, int size, void* user_data);

// Converts 1..4 channels of 8 or 16 bits to RGBA8 (grey -> RGB, missing alpha -> 255). Returns
// false when the sizes do not add up. Used when a tinygltf::Image did not come from
// decode_image_rgba8.
bool to_rgba8(int width, int height, int channels, int bits, const std::vector<unsigned char>& in,
              std::vector<std::uint8_t>& out);

}  // namespace gd::asset
