#include "render/font.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>

#define STB_TRUETYPE_IMPLEMENTATION
#include <stb_truetype.h>

namespace gd {

namespace {
constexpr int kFirst = 32;
constexpr int kCount = 224;  // 32..255: ASCII and Latin-1 (degree sign, multiplication sign)
constexpr int kSolidRows = 4;
}  // namespace

std::vector<std::uint8_t> read_font_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open font file (install fonts-dejavu-core)");
  // One read of the whole file (a byte-at-a-time istreambuf_iterator copy of the 340 KB font cost
  // a few milliseconds of every one-shot render).
  std::vector<std::uint8_t> data;
  f.seekg(0, std::ios::end);
  const std::streamoff size = f.tellg();
  if (size > 0) {
    data.resize(static_cast<std::size_t>(size));
    f.seekg(0, std::ios::beg);
    f.read(reinterpret_cast<char*>(data.data()), size);
    if (f.gcount() != size) throw std::runtime_error(path + ": cannot read font file");
  } else if (size < 0) {  // not seekable: read it as a stream
    f.clear();
    data.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  }
  if (data.empty()) throw std::runtime_error(path + ": font file is empty");
  return data;
}

FontAtlas::FontAtlas(const std::vector<std::uint8_t>& ttf, const std::string& name, float em_px)
    : em_(em_px) {
  stbtt_fontinfo info;
  if (ttf.empty() || !stbtt_InitFont(&info, ttf.data(), stbtt_GetFontOffsetForIndex(ttf.data(), 0)))
    throw std::runtime_error(name + ": not a TrueType font");
  const float scale = stbtt_ScaleForMappingEmToPixels(&info, em_px);
  int asc = 0, desc = 0, gap = 0;
  stbtt_GetFontVMetrics(&info, &asc, &desc, &gap);
  ascent_ = static_cast<float>(asc) * scale;
  line_height_ = std::ceil(static_cast<float>(asc - desc + gap) * scale);

  // Square-ish atlas sized for 224 glyphs of this size, rounded up to a multiple of 64.
  const int cell = static_cast<int>(std::ceil(em_px * 1.3f)) + 2;
  width_ = ((cell * 16 + 63) / 64) * 64;
  packed_height_ = ((cell * 15 + 63) / 64) * 64;
  height_ = packed_height_ + kSolidRows;
  pixels_.assign(static_cast<size_t>(width_) * static_cast<size_t>(height_), 0);

  std::vector<stbtt_packedchar> chars(kCount);
  stbtt_pack_context pc;
  if (!stbtt_PackBegin(&pc, pixels_.data(), width_, packed_height_, width_, 1, nullptr))
    throw std::runtime_error(name + ": cannot start packing the font atlas");
  stbtt_PackSetOversampling(&pc, 1, 1);  // no oversampling: exact, deterministic coverage
  const int ok = stbtt_PackFontRange(&pc, ttf.data(), 0, STBTT_POINT_SIZE(em_px), kFirst, kCount,
                                     chars.data());
  stbtt_PackEnd(&pc);
  if (!ok) throw std::runtime_error(name + ": font atlas too small for size " + std::to_string(em_px));
  // Rows below the packed area are solid: panels sample them.
  for (size_t i = static_cast<size_t>(width_) * static_cast<size_t>(packed_height_); i < pixels_.size(); ++i)
    pixels_[i] = 255;
  glyphs_.reserve(kCount);
  for (const stbtt_packedchar& c : chars)
    glyphs_.push_back({c.x0, c.y0, c.x1, c.y1, c.xoff, c.yoff, c.xadvance, c.xoff2, c.yoff2});
}

glm::vec2 FontAtlas::solid_uv() const {
  return {0.5f / static_cast<float>(width_),
          (static_cast<float>(packed_height_) + kSolidRows * 0.5f) / static_cast<float>(height_)};
}

std::vector<std::uint32_t> decode_utf8(const std::string& s) {
  std::vector<std::uint32_t> out;
  for (size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    int len = b < 0x80 ? 1 : (b >> 5) == 6 ? 2 : (b >> 4) == 14 ? 3 : (b >> 3) == 30 ? 4 : 0;
    if (len == 0 || i + static_cast<size_t>(len) > s.size()) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    std::uint32_t cp = len == 1 ? b : b & (0x7F >> len);
    bool bad = false;
    for (int k = 1; k < len; ++k) {
      const auto c = static_cast<unsigned char>(s[i + static_cast<size_t>(k)]);
      if ((c >> 6) != 2) bad = true;
      cp = (cp << 6) | (c & 0x3F);
    }
    out.push_back(bad ? 0xFFFD : cp);
    i += bad ? 1 : static_cast<size_t>(len);
  }
  return out;
}

float FontAtlas::layout(const std::string& utf8, float x, float y, std::vector<GlyphQuad>& out) const {
  const float x_start = x;
  const float iw = 1.0f / static_cast<float>(width_), ih = 1.0f / static_cast<float>(height_);
  for (std::uint32_t cp : decode_utf8(utf8)) {
    if (cp < kFirst || cp >= kFirst + kCount) cp = '?';
    const Glyph& g = glyphs_[cp - kFirst];
    // Snap the pen to whole pixels so glyphs are sampled texel for texel.
    const float px = std::round(x), py = std::round(y);
    if (g.x1 > g.x0) {
      out.push_back({{px + g.xoff, py + g.yoff}, {px + g.xoff2, py + g.yoff2},
                     {g.x0 * iw, g.y0 * ih}, {g.x1 * iw, g.y1 * ih}});
    }
    x += g.xadvance;
  }
  return x - x_start;
}

float FontAtlas::measure(const std::string& utf8) const {
  float w = 0;
  for (std::uint32_t cp : decode_utf8(utf8)) {
    if (cp < kFirst || cp >= kFirst + kCount) cp = '?';
    w += glyphs_[cp - kFirst].xadvance;
  }
  return w;
}

}  // namespace gd
