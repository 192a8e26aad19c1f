// See image_decode.h. Called by tinygltf through a function pointer: never throws.
#include "asset/image_decode.h"

#include <cstring>

#include <stb/stb_image.h>

#include "asset/limits.h"

namespace gd::asset {

namespace {

bool is_png(const unsigned char* b, int size) {
  static constexpr unsigned char kMagic[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return size >= 8 && std::memcmp(b, kMagic, 8) == 0;
}

bool is_jpeg(const unsigned char* b, int size) {
  return size >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF;
}

std::string label(int index) { return "image " + std::to_string(index); }

// stb_image grows its IDAT buffer to each chunk's declared length before it reads the chunk, so
// a 79-byte PNG declaring a 1.7 GB IDAT made it reserve 1.7 GB (found by tests/fuzz). Every chunk
// up to IEND must fit in the bytes there are; then its buffers stay within the file's size.
bool png_chunks_fit(const unsigned char* b, int size, std::string& why) {
  std::size_t at = 8;  // after the signature
  const auto n = static_cast<std::size_t>(size);
  for (int chunk = 0; at + 8 <= n; ++chunk) {
    const std::size_t length = (std::size_t{b[at]} << 24) | (std::size_t{b[at + 1]} << 16) |
                               (std::size_t{b[at + 2]} << 8) | std::size_t{b[at + 3]};
    const std::string type(reinterpret_cast<const char*>(b + at + 4), 4);
    if (length > n - at - 8 || n - at - 8 - length < 4) {  // data, then a 4-byte CRC
      why = "PNG chunk " + std::to_string(chunk) + " declares " + std::to_string(length) +
            " bytes, more than the file holds";
      return false;
    }
    if (type == "IEND") return true;
    at += 12 + length;
  }
  return true;
}

// Frees stb_image's result on every path.
struct StbPixels {
  unsigned char* p = nullptr;
  ~StbPixels() {
    if (p) stbi_image_free(p);
  }
};

}  // namespace

bool decode_image_rgba8(tinygltf::Image* image, int image_index, std::string* err, std::string*,
                        int required_width, int required_height, const unsigned char* bytes,
                        int size, void* user_data) {
  auto report = [err](const std::string& message) {
    if (err) *err += message + "\n";
    return false;
  };
  try {
    if (image == nullptr || bytes == nullptr || size <= 0)
      return report(label(image_index) + " has no data");
    if (!is_png(bytes, size) && !is_jpeg(bytes, size)) {
      return report(label(image_index) + " is not a PNG or JPEG file (glTF allows only these)");
    }
    if (std::string why; is_png(bytes, size) && !png_chunks_fit(bytes, size, why))
      return report(label(image_index) + ": cannot decode (" + why + ")");
    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_memory(bytes, size, &w, &h, &channels)) {
      return report(label(image_index) + ": cannot read the image header (" +
                    std::string(stbi_failure_reason() ? stbi_failure_reason() : "unknown") + ")");
    }
    if (w < 1 || h < 1 || w > kMaxImageDim || h > kMaxImageDim) {
      return report(label(image_index) + " is " + std::to_string(w) + "x" + std::to_string(h) +
                    ", outside 1x1 .. " + std::to_string(kMaxImageDim) + "x" +
                    std::to_string(kMaxImageDim));
    }
    if ((required_width > 0 && required_width != w) ||
        (required_height > 0 && required_height != h)) {
      return report(label(image_index) + " is " + std::to_string(w) + "x" + std::to_string(h) +
                    ", not the declared " + std::to_string(required_width) + "x" +
                    std::to_string(required_height));
    }
    // w, h <= 16384, so this is at most 2^30 and cannot overflow a size_t.
    const std::size_t bytes_out = static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4;
    auto* budget = static_cast<ImageBudget*>(user_data);
    if (budget) {
      if (bytes_out > kMaxTotalImageBytes - budget->decoded_bytes) {
        return report("images total more than " + std::to_string(kMaxTotalImageBytes) +
                      " decoded bytes (the limit)");
      }
      budget->decoded_bytes += bytes_out;
    }
    int dw = 0, dh = 0, dc = 0;
    StbPixels pixels;
    // Asking for 4 channels makes stb_image convert grey/RGB/16-bit input to 8-bit RGBA itself.
    pixels.p = stbi_load_from_memory(bytes, size, &dw, &dh, &dc, 4);
    if (!pixels.p) {
      return report(label(image_index) + ": cannot decode (" +
                    std::string(stbi_failure_reason() ? stbi_failure_reason() : "unknown") + ")");
    }
    if (dw != w || dh != h) return report(label(image_index) + ": size changed while decoding");
    image->width = w;
    image->height = h;
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image->image.assign(pixels.p, pixels.p + bytes_out);
    return true;
  } catch (...) {
    return report(label(image_index) + ": out of memory");
  }
}

bool to_rgba8(int width, int height, int channels, int bits, const std::vector<unsigned char>& in,
              std::vector<std::uint8_t>& out) {
  if (width < 1 || height < 1 || width > kMaxImageDim || height > kMaxImageDim) return false;
  if (channels < 1 || channels > 4 || (bits != 8 && bits != 16)) return false;
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const std::size_t bytes_per_sample = static_cast<std::size_t>(bits / 8);
  if (in.size() != pixels * static_cast<std::size_t>(channels) * bytes_per_sample) return false;
  out.assign(pixels * 4, 255);
  for (std::size_t p = 0; p < pixels; ++p) {
    std::uint8_t s[4] = {0, 0, 0, 255};
    for (int c = 0; c < channels; ++c) {
      const std::size_t at =
          (p * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)) * bytes_per_sample;
      // 16-bit samples are stored in machine order by stb_image; keep the high byte.
      if (bits == 8) {
        s[c] = in[at];
      } else {
        std::uint16_t v;
        std::memcpy(&v, &in[at], 2);
        s[c] = static_cast<std::uint8_t>(v >> 8);
      }
    }
    std::uint8_t* d = &out[p * 4];
    if (channels <= 2) {  // grey or grey + alpha
      d[0] = d[1] = d[2] = s[0];
      d[3] = channels == 2 ? s[1] : 255;
    } else {
      d[0] = s[0];
      d[1] = s[1];
      d[2] = s[2];
      d[3] = channels == 4 ? s[3] : 255;
    }
  }
  return true;
}

}  // namespace gd::asset
