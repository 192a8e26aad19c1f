#include "platform/png_writer.h"

#include "platform/atomic_file.h"

#include <libdeflate.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>

namespace gd {
namespace {

constexpr int kMaxPngSide = 16384;  // (4w + 1) * h stays far below any size_t limit

// The zlib stream's input is, per image row from the top, the filter byte 0 (none) and the row:
// (4 * width + 1) * height bytes. It is made in the caller's buffer, which needs `height` bytes
// of spare capacity for that (Offscreen::read_rgba leaves them). A separate image-sized buffer
// would cost more than the compression: fresh pages are what a one-shot render pays most for
// after llvmpipe's own work (on the benchmark machine, first writes to 3.7 MB of new memory took
// about 20 ms, MAP_POPULATE or not), while the readback's pages are already there.
void filter_rows_in_place(std::vector<std::uint8_t>& buf, int width, int height) {
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  const auto h = static_cast<std::size_t>(height);
  // Readback is bottom-up, PNG top-down: swap the rows once, through one row of scratch.
  std::vector<std::uint8_t> scratch(row);
  for (std::size_t y = 0; y < h / 2; ++y) {
    std::uint8_t* const a = buf.data() + y * row;
    std::uint8_t* const b = buf.data() + (h - 1 - y) * row;
    std::memcpy(scratch.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, scratch.data(), row);
  }
  // Each row moves right by its index + 1; from the last row back, no row is overwritten before
  // it has moved.
  buf.resize(buf.size() + h);
  for (std::size_t y = h; y-- > 0;) {
    std::memmove(buf.data() + y * (row + 1) + 1, buf.data() + y * row, row);
    buf[y * (row + 1)] = 0;
  }
}

struct Compressor {
  explicit Compressor(int level) : c(libdeflate_alloc_compressor(level)) {
    if (!c) throw std::bad_alloc();
  }
  ~Compressor() { libdeflate_free_compressor(c); }
  Compressor(const Compressor&) = delete;
  Compressor& operator=(const Compressor&) = delete;
  libdeflate_compressor* c;
};

void put_be32(std::uint8_t* q, std::uint32_t v) {
  q[0] = static_cast<std::uint8_t>(v >> 24);
  q[1] = static_cast<std::uint8_t>(v >> 16);
  q[2] = static_cast<std::uint8_t>(v >> 8);
  q[3] = static_cast<std::uint8_t>(v);
}

// A chunk's CRC covers its type and data (`n` bytes from `type`).
void put_crc(std::uint8_t* at, const std::uint8_t* type, std::size_t n) {
  put_be32(at, libdeflate_crc32(0, type, n));
}

struct EncodedPng {
  std::unique_ptr<std::uint8_t[]> bytes;  // uninitialised beyond `size`: untouched pages are free
  std::size_t size = 0;
};

// Signature, IHDR, one IDAT holding libdeflate's zlib stream, IEND. `buf` holds the image and
// becomes the filtered rows. Throws std::bad_alloc.
EncodedPng encode_png(int width, int height, std::vector<std::uint8_t>& buf, int level) {
  filter_rows_in_place(buf, width, height);
  const Compressor compressor(level);
  const std::size_t zlib_bound = libdeflate_zlib_compress_bound(compressor.c, buf.size());
  constexpr std::size_t kBefore = 8 + 25 + 8, kAfter = 4 + 12;  // around the zlib stream
  EncodedPng png;
  png.bytes.reset(new std::uint8_t[kBefore + zlib_bound + kAfter]);
  std::uint8_t* const p = png.bytes.get();
  std::uint8_t* const zlib = p + kBefore;
  const std::size_t zlib_size =
      libdeflate_zlib_compress(compressor.c, buf.data(), buf.size(), zlib, zlib_bound);
  if (zlib_size == 0) throw std::bad_alloc();  // cannot happen with the bound's room

  static const std::uint8_t signature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  std::memcpy(p, signature, 8);
  std::uint8_t* const ihdr = p + 8;
  put_be32(ihdr, 13);
  std::memcpy(ihdr + 4, "IHDR", 4);
  put_be32(ihdr + 8, static_cast<std::uint32_t>(width));
  put_be32(ihdr + 12, static_cast<std::uint32_t>(height));
  ihdr[16] = 8;                        // bits per channel
  ihdr[17] = 6;                        // RGBA
  ihdr[18] = ihdr[19] = ihdr[20] = 0;  // deflate, adaptive filtering (here: none), no interlace
  put_crc(ihdr + 21, ihdr + 4, 4 + 13);
  std::uint8_t* const idat = ihdr + 25;
  put_be32(idat, static_cast<std::uint32_t>(zlib_size));
  std::memcpy(idat + 4, "IDAT", 4);
  put_crc(zlib + zlib_size, idat + 4, 4 + zlib_size);
  std::uint8_t* const iend = zlib + zlib_size + 4;
  put_be32(iend, 0);
  std::memcpy(iend + 4, "IEND", 4);
  put_crc(iend + 8, iend + 4, 4);
  png.size = static_cast<std::size_t>(iend + 12 - p);
  return png;
}

}  // namespace

void write_png(const std::string& path, int width, int height,
               std::vector<std::uint8_t>&& rgba_bottom_up, int compression_level) {
  if (width < 1 || height < 1 || width > kMaxPngSide || height > kMaxPngSide) {
    throw std::invalid_argument("write_png " + path + ": size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is not 1.." +
                                std::to_string(kMaxPngSide) + " each side");
  }
  const std::size_t expected = static_cast<std::size_t>(width) * height * 4;
  if (rgba_bottom_up.size() != expected) {
    throw std::invalid_argument("write_png " + path + ": " + std::to_string(rgba_bottom_up.size()) +
                                " bytes for " + std::to_string(width) + "x" +
                                std::to_string(height) + " RGBA (need " + std::to_string(expected) +
                                ")");
  }
  if (compression_level < 0 || compression_level > 9) {
    throw std::invalid_argument("write_png " + path + ": compression level " +
                                std::to_string(compression_level) + " is not 0..9");
  }
  EncodedPng png;
  try {
    if (rgba_bottom_up.capacity() < expected + static_cast<std::size_t>(height))
      rgba_bottom_up.reserve(expected + static_cast<std::size_t>(height));
    png = encode_png(width, height, rgba_bottom_up, compression_level);
  } catch (const std::bad_alloc&) {
    throw OutputError(path + ": cannot write (out of memory while encoding the PNG)");
  }

  write_file_atomic(path, png.bytes.get(), png.size);
}

void write_png(const std::string& path, int width, int height,
               const std::vector<std::uint8_t>& rgba_bottom_up, int compression_level) {
  std::vector<std::uint8_t> copy;
  copy.reserve(rgba_bottom_up.size() +
               static_cast<std::size_t>(std::clamp(height, 0, kMaxPngSide)));
  copy.assign(rgba_bottom_up.begin(), rgba_bottom_up.end());
  write_png(path, width, height, std::move(copy), compression_level);
}

}  // namespace gd
