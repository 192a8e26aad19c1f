// The tests' PNG reader: libspng, strict. A chunk CRC or the zlib stream's Adler-32 that does not
// match, a chunk out of order, missing or cut short, or bytes after IEND make it fail, so every
// test that reads a PNG written by write_png also checks that the file is valid.
#include <spng.h>
#include <zlib.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <memory>

#include "test_util.h"

namespace gd::test {

namespace {

std::uint32_t be32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         p[3];
}

// Every chunk from the signature on, walked independently of libspng (which, in 0.7.3, reads
// IHDR without checking its CRC): each CRC must match (zlib's crc32), and the lengths must add up
// to the file exactly, ending in IEND.
std::string chunk_layout_problem(const std::vector<std::uint8_t>& f) {
  static const std::uint8_t signature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  if (f.size() < 8 || !std::equal(signature, signature + 8, f.begin())) return "no PNG signature";
  std::size_t at = 8;
  std::string last;
  while (at + 12 <= f.size()) {
    const std::uint32_t n = be32(&f[at]);
    last.assign(f.begin() + static_cast<long>(at) + 4, f.begin() + static_cast<long>(at) + 8);
    if (at + 12 + n > f.size()) return "chunk " + last + " runs past the end of the file";
    if (crc32(0, &f[at + 4], 4 + n) != be32(&f[at + 8 + n])) return "chunk " + last + ": bad CRC";
    at += 12 + n;
    if (last == "IEND") break;
  }
  if (last != "IEND") return "no IEND chunk";
  if (at != f.size()) return std::to_string(f.size() - at) + " bytes after IEND";
  return "";
}

}  // namespace

Image read_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> file((std::istreambuf_iterator<char>(in)), {});
  Image image;
  if (!in.good() && !in.eof()) return {0, 0, {}, path + ": cannot read"};
  if (std::string p = chunk_layout_problem(file); !p.empty()) return {0, 0, {}, path + ": " + p};

  const std::unique_ptr<spng_ctx, void (*)(spng_ctx*)> ctx(spng_ctx_new(0), spng_ctx_free);
  // SPNG_CRC_ERROR for critical and ancillary chunks alike; Adler-32 is checked by default.
  int e = spng_set_crc_action(ctx.get(), SPNG_CRC_ERROR, SPNG_CRC_ERROR);
  if (!e) e = spng_set_image_limits(ctx.get(), 16384, 16384);  // write_png's own limit
  if (!e) e = spng_set_png_buffer(ctx.get(), file.data(), file.size());
  spng_ihdr ihdr{};
  if (!e) e = spng_get_ihdr(ctx.get(), &ihdr);
  std::size_t size = 0;
  if (!e) e = spng_decoded_image_size(ctx.get(), SPNG_FMT_RGBA8, &size);
  std::vector<std::uint8_t> rgba(size);
  if (!e) e = spng_decode_image(ctx.get(), rgba.data(), size, SPNG_FMT_RGBA8, 0);
  if (!e) e = spng_decode_chunks(ctx.get());  // the chunks after the image data, up to IEND
  if (e) return {0, 0, {}, path + ": " + spng_strerror(e)};
  image.width = static_cast<int>(ihdr.width);
  image.height = static_cast<int>(ihdr.height);
  image.rgba = std::move(rgba);
  return image;
}

}  // namespace gd::test
