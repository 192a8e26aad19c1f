#include "platform/png_writer.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>
#include <new>

// The one place stb_image_write's code is compiled. STATIC keeps its functions and its settings
// (stbi_write_png_compression_level) private to this file: Debian's libstb, which PkgConfig::STB
// links, exports the same names.
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

namespace gd {
namespace {

constexpr int kMaxPngSide = 16384;  // keeps stb's int byte counts ((4w + 1) * h) from overflowing

std::mutex stb_mutex;  // stb's compression level and flip flag are global settings
std::atomic<unsigned> temp_counter{0};

[[noreturn]] void cannot_write(const std::string& path, const std::string& reason) {
  throw OutputError(path + ": cannot write (" + reason + ")");
}

void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<unsigned char>*>(context);
  const auto* bytes = static_cast<const unsigned char*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

// ---- Level 1: our own fast encoder -------------------------------------------------------------
// stb's encoder spends most of a one-shot render's time (about 65 ms for 1280x720 at any level: it
// tries all five filters on every row, then runs a hash-chain matcher). Level 1 instead writes
// filter type 0 (none) on every row and one fixed-Huffman deflate block from a greedy LZ77 matcher
// with one candidate per 4-byte hash: about 4 ms for 1280x720, and on the golden scenes about 11%
// larger files than stb's level 8 (filter 0 also gave the smallest files of 0, 1, 2 and
// per-row 1-or-2 for these flat, synthetic images). Any PNG decoder reads it; the pixels are the
// same whatever the level.

// Deflate's fixed Huffman code (RFC 1951, 3.2.6), bit-reversed for deflate's LSB-first stream, and
// the length symbols for match lengths 3..258.
struct FixedCode {
  std::uint16_t code[288];
  std::uint8_t bits[288];
  std::uint16_t len_symbol[259];
  std::uint8_t len_extra_bits[259];
  std::uint16_t len_extra[259];
  std::uint8_t dist_code[30];  // the 5-bit distance codes, bit-reversed

  static std::uint16_t reverse(unsigned v, int n) {
    unsigned r = 0;
    for (int i = 0; i < n; ++i) r |= ((v >> i) & 1u) << (n - 1 - i);
    return static_cast<std::uint16_t>(r);
  }

  FixedCode() {
    for (int s = 0; s < 288; ++s) {
      const unsigned c = s < 144   ? 0x30u + s
                         : s < 256 ? 0x190u + (s - 144)
                         : s < 280 ? s - 256u
                                   : 0xC0u + (s - 280);
      const int n = s < 144 ? 8 : s < 256 ? 9 : s < 280 ? 7 : 8;
      code[s] = reverse(c, n);
      bits[s] = static_cast<std::uint8_t>(n);
    }
    static const std::uint16_t base[29] = {3,  4,  5,  6,   7,   8,   9,   10,  11, 13,
                                           15, 17, 19, 23,  27,  31,  35,  43,  51, 59,
                                           67, 83, 99, 115, 131, 163, 195, 227, 258};
    static const std::uint8_t extra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                           2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
    for (int s = 0; s < 29; ++s) {
      const int last = s == 28 ? 258 : base[s + 1] - 1;  // 258 has a symbol of its own
      for (int len = base[s]; len <= last; ++len) {
        len_symbol[len] = static_cast<std::uint16_t>(257 + s);
        len_extra_bits[len] = extra[s];
        len_extra[len] = static_cast<std::uint16_t>(len - base[s]);
      }
    }
    for (unsigned s = 0; s < 30; ++s) dist_code[s] = static_cast<std::uint8_t>(reverse(s, 5));
  }
};

// Bits into bytes, least significant first, as deflate wants. `out` must have room.
class BitWriter {
 public:
  explicit BitWriter(std::uint8_t* out) : out_(out), start_(out) {}
  void put(std::uint32_t value, int n) {  // n <= 16
    acc_ |= static_cast<std::uint64_t>(value) << count_;
    count_ += n;
    if (count_ >= 32) {
      for (int k = 0; k < 4; ++k) *out_++ = static_cast<std::uint8_t>(acc_ >> (8 * k));
      acc_ >>= 32;
      count_ -= 32;
    }
  }
  std::size_t finish() {  // pads the last byte with zero bits; returns the bytes written
    for (; count_ > 0; count_ -= 8) {
      *out_++ = static_cast<std::uint8_t>(acc_);
      acc_ >>= 8;
    }
    return static_cast<std::size_t>(out_ - start_);
  }

 private:
  std::uint8_t* out_;
  std::uint8_t* start_;
  std::uint64_t acc_ = 0;
  int count_ = 0;
};

std::uint32_t load32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

std::uint64_t load64(const std::uint8_t* p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

// How many bytes a and b have in common from the start, up to max.
std::size_t common_length(const std::uint8_t* a, const std::uint8_t* b, std::size_t max) {
  std::size_t n = 0;
  if constexpr (__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__) {
    for (; n + 8 <= max; n += 8) {
      const std::uint64_t x = load64(a + n) ^ load64(b + n);
      if (x != 0) return n + static_cast<std::size_t>(__builtin_ctzll(x) >> 3);
    }
  }
  while (n < max && a[n] == b[n]) ++n;
  return n;
}

// Adler-32 (the zlib stream's checksum), updated a span at a time.
class Adler32 {
 public:
  void update(const std::uint8_t* p, std::size_t n) {
    while (n > 0) {
      std::size_t k = std::min<std::size_t>(n, 5552);  // the most bytes before b can overflow
      n -= k;
      for (; k >= 4; k -= 4, p += 4) {
        b_ += 4 * a_ + 4u * p[0] + 3u * p[1] + 2u * p[2] + p[3];
        a_ += 0u + p[0] + p[1] + p[2] + p[3];
      }
      for (; k > 0; --k) {
        a_ += *p++;
        b_ += a_;
      }
      a_ %= 65521;
      b_ %= 65521;
    }
  }
  std::uint32_t value() const { return (b_ << 16) | a_; }

 private:
  std::uint32_t a_ = 1, b_ = 0;
};

// The zlib stream's input is, per image row from the top, a filter byte (0: none) and the row's
// bytes. Those are read straight from the bottom-up readback, without a staging copy: a copy is
// one more buffer as large as the image, and fresh pages are what a one-shot render pays most for
// after llvmpipe's own work (on the benchmark machine faulting in 3.7 MB took about 20 ms).
//
// One fixed-Huffman deflate block: greedy LZ77 with the most recent position of the same 4 bytes as
// the only candidate. A match stays inside one image row, in the current row and in the row it
// copies from (so the filter bytes between rows are literals); the previous pixel and the same
// pixel one row up are both within deflate's 32 KiB window for rows up to 8191 pixels. Returns the
// deflate bytes written to out (at most ((4 * width + 1) * height) * 9 / 8 + 8).
std::size_t deflate_rows(const std::uint8_t* rgba_bottom_up, int width, int height,
                         std::uint8_t* out, Adler32& adler) {
  static const FixedCode fc;
  constexpr int kHashBits = 15;
  constexpr std::size_t kWindow = 32768, kMaxMatch = 258;
  struct Seen {
    std::uint32_t stream_pos;  // position in the zlib input + 1; 0 = none yet
    std::uint32_t pixel_pos;   // the same byte's offset in rgba_bottom_up
  };
  const std::unique_ptr<Seen[]> last(new Seen[std::size_t{1} << kHashBits]());
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  const std::uint8_t zero = 0;
  BitWriter bw(out);
  bw.put(1, 1);  // BFINAL: the only block
  bw.put(1, 2);  // BTYPE 01: fixed Huffman codes
  const auto literal = [&](std::uint8_t b) { bw.put(fc.code[b], fc.bits[b]); };
  for (int y = 0; y < height; ++y) {
    const std::size_t row_offset = static_cast<std::size_t>(height - 1 - y) * row;
    const std::uint8_t* const src = rgba_bottom_up + row_offset;
    const std::size_t stream_row =
        static_cast<std::size_t>(y) * (row + 1) + 1;  // after the filter byte
    literal(0);                                       // filter type 0
    adler.update(&zero, 1);
    adler.update(src, row);
    std::size_t x = 0;
    while (x + 4 <= row) {
      const std::uint32_t v = load32(src + x);
      const std::uint32_t h = (v * 2654435761u) >> (32 - kHashBits);
      const Seen cand = last[h];
      const std::size_t here = stream_row + x;
      last[h] = {static_cast<std::uint32_t>(here + 1), static_cast<std::uint32_t>(row_offset + x)};
      const std::size_t dist = here + 1 - cand.stream_pos;
      if (cand.stream_pos == 0 || dist > kWindow || load32(rgba_bottom_up + cand.pixel_pos) != v) {
        literal(src[x]);
        ++x;
        continue;
      }
      const std::uint8_t* const from = rgba_bottom_up + cand.pixel_pos;
      const std::size_t from_left = row - cand.pixel_pos % row;  // bytes to the end of its row
      const std::size_t max = std::min({kMaxMatch, row - x, from_left});
      const std::size_t len = 4 + common_length(from + 4, src + x + 4, max - 4);
      const unsigned sym = fc.len_symbol[len];
      bw.put(fc.code[sym], fc.bits[sym]);
      if (fc.len_extra_bits[len]) bw.put(fc.len_extra[len], fc.len_extra_bits[len]);
      // Distance symbols: 1..4 are 0..3; above, two symbols per power of two, with extra bits.
      if (dist <= 4) {
        bw.put(fc.dist_code[dist - 1], 5);
      } else {
        const auto d = static_cast<std::uint32_t>(dist - 1);
        const int k = 31 - __builtin_clz(d);  // 2..14
        const unsigned dsym = 2u * static_cast<unsigned>(k) + ((d >> (k - 1)) & 1u);
        const int extra_bits = k - 1;
        bw.put(fc.dist_code[dsym], 5);
        bw.put(d - ((2u + (dsym & 1u)) << extra_bits), extra_bits);
      }
      x += len;
    }
    for (; x < row; ++x) literal(src[x]);
  }
  bw.put(fc.code[256], fc.bits[256]);  // end of block
  return bw.finish();
}

std::uint32_t crc32(const std::uint8_t* p, std::size_t n) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) crc = table[(crc ^ p[i]) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

void put_be32(std::uint8_t* q, std::uint32_t v) {
  q[0] = static_cast<std::uint8_t>(v >> 24);
  q[1] = static_cast<std::uint8_t>(v >> 16);
  q[2] = static_cast<std::uint8_t>(v >> 8);
  q[3] = static_cast<std::uint8_t>(v);
}

// An encoded file: either encoder's bytes, without copying them into a common container.
struct EncodedPng {
  std::unique_ptr<unsigned char[]> buffer;  // the fast encoder's (larger than size)
  std::vector<unsigned char> bytes;         // stb's
  const unsigned char* data = nullptr;
  std::size_t size = 0;
};

// An empty result (size 0) when memory runs out, as stb's encoder gives.
EncodedPng encode_png_fast(int width, int height,
                           const std::vector<std::uint8_t>& rgba_bottom_up) try {
  const std::size_t raw_size =
      (static_cast<std::size_t>(width) * 4 + 1) * static_cast<std::size_t>(height);
  // Signature, IHDR, IDAT (zlib header, deflate, Adler-32), IEND. Left uninitialised: the untouched
  // pages of the worst-case bound cost nothing.
  const std::size_t bound = 8 + 25 + 8 + 2 + (raw_size + raw_size / 8 + 16) + 4 + 4 + 12;
  EncodedPng png;
  png.buffer.reset(new unsigned char[bound]);
  std::uint8_t* const p = png.buffer.get();
  static const std::uint8_t signature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  std::memcpy(p, signature, 8);
  std::uint8_t* const ihdr = p + 8;
  put_be32(ihdr, 13);
  std::memcpy(ihdr + 4, "IHDR", 4);
  put_be32(ihdr + 8, static_cast<std::uint32_t>(width));
  put_be32(ihdr + 12, static_cast<std::uint32_t>(height));
  ihdr[16] = 8;                        // bits per channel
  ihdr[17] = 6;                        // RGBA
  ihdr[18] = ihdr[19] = ihdr[20] = 0;  // deflate, adaptive filtering, no interlace
  put_be32(ihdr + 21, crc32(ihdr + 4, 17));
  std::uint8_t* const idat = ihdr + 25;
  std::memcpy(idat + 4, "IDAT", 4);
  std::uint8_t* const zlib = idat + 8;
  zlib[0] = 0x78;  // deflate, 32 KiB window
  zlib[1] = 0x01;  // "fastest", no dictionary (0x7801 is a multiple of 31)
  Adler32 adler;
  const std::size_t deflated = deflate_rows(rgba_bottom_up.data(), width, height, zlib + 2, adler);
  put_be32(zlib + 2 + deflated, adler.value());
  const std::size_t zlib_size = 2 + deflated + 4;
  put_be32(idat, static_cast<std::uint32_t>(zlib_size));
  put_be32(idat + 8 + zlib_size, crc32(idat + 4, 4 + zlib_size));
  std::uint8_t* const iend = idat + 12 + zlib_size;
  put_be32(iend, 0);
  std::memcpy(iend + 4, "IEND", 4);
  put_be32(iend + 8, crc32(iend + 4, 4));
  png.data = p;
  png.size = static_cast<std::size_t>(iend + 12 - p);
  return png;
} catch (const std::bad_alloc&) {
  return {};
}

// ---- Levels 0 and 2..9: stb_image_write --------------------------------------------------------
EncodedPng encode_png(int width, int height, const std::vector<std::uint8_t>& rgba_bottom_up,
                      int compression_level) {
  if (compression_level == 1) return encode_png_fast(width, height, rgba_bottom_up);
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  EncodedPng png;
  png.bytes.reserve(row * static_cast<std::size_t>(height) / 8);
  std::lock_guard<std::mutex> lock(stb_mutex);
  stbi_write_png_compression_level = compression_level;
  // Readback is bottom-up, PNG is top-down: stb reads the rows in reverse (no copy).
  stbi_flip_vertically_on_write(1);
  const int ok = stbi_write_png_to_func(&append_bytes, &png.bytes, width, height, 4,
                                        rgba_bottom_up.data(), static_cast<int>(row));
  if (ok == 0) png.bytes.clear();
  png.data = png.bytes.data();
  png.size = png.bytes.size();
  return png;
}

// Writes all of `bytes` to `fd`; false with errno set on failure.
bool write_all(int fd, const unsigned char* bytes, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, bytes, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    bytes += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

void write_png(const std::string& path, int width, int height,
               const std::vector<std::uint8_t>& rgba_bottom_up, int compression_level) {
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
  const EncodedPng png = encode_png(width, height, rgba_bottom_up, compression_level);
  if (png.size == 0) cannot_write(path, "PNG encoding failed (out of memory?)");

  // A temporary name in the same folder, so that rename() is atomic: PATH is never half-written.
  // No fsync: this protects against our own crash, not against losing power.
  const std::string temp =
      path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(temp_counter++);
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) cannot_write(path, std::strerror(errno));
  const bool written = write_all(fd, png.data, png.size);
  int saved_errno = errno;
  const bool closed = ::close(fd) == 0;
  if (written && !closed) saved_errno = errno;
  if (!written || !closed) {
    ::unlink(temp.c_str());
    cannot_write(path, std::strerror(saved_errno));
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    saved_errno = errno;
    ::unlink(temp.c_str());
    cannot_write(path, std::strerror(saved_errno));
  }
}

}  // namespace gd
