#include "text/font_face.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>

#define STB_TRUETYPE_IMPLEMENTATION
#include <stb_truetype.h>

namespace gd {

struct FontFace::Info {
  stbtt_fontinfo font;
};

namespace {

std::vector<std::uint8_t> read_font_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open font file (install fonts-dejavu-core)");
  // One read of the whole file (a byte-at-a-time copy of the 340 KB font cost a few
  // milliseconds of every one-shot render).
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

}  // namespace

int baked_em_px(float em_px) { return std::max(6, static_cast<int>(std::lround(em_px))); }

std::shared_ptr<const FontFace> FontFace::load(const std::string& path) {
  return std::make_shared<const FontFace>(read_font_file(path), path);
}

FontFace::FontFace(std::vector<std::uint8_t> ttf, std::string name)
    : ttf_(std::move(ttf)), name_(std::move(name)), info_(std::make_unique<Info>()) {
  if (ttf_.empty() ||
      !stbtt_InitFont(&info_->font, ttf_.data(), stbtt_GetFontOffsetForIndex(ttf_.data(), 0)))
    throw std::runtime_error(name_ + ": not a TrueType font");
  for (std::uint32_t cp : hud_code_points())
    if (cp < 128 || stbtt_FindGlyphIndex(&info_->font, static_cast<int>(cp)) != 0)
      drawable_.push_back(cp);
}

bool FontFace::can_draw(std::uint32_t cp) const {
  return std::binary_search(drawable_.begin(), drawable_.end(), cp);
}

const std::vector<std::uint32_t>& hud_code_points() {
  static const std::vector<std::uint32_t> points = [] {
    std::vector<std::uint32_t> p;
    const auto range = [&](std::uint32_t from, std::uint32_t to) {  // inclusive
      for (std::uint32_t c = from; c <= to; ++c) p.push_back(c);
    };
    range(0x20, 0x7E);    // ASCII
    range(0xA0, 0xFF);    // Latin-1: degree, middle dot, superscripts one to three, times
    range(0x391, 0x3A1);  // Greek capitals (no U+03A2)
    range(0x3A3, 0x3A9);
    range(0x3B1, 0x3C9);    // Greek small letters: alpha ... omega, theta, phi, psi
    range(0x2010, 0x2015);  // hyphens and dashes
    range(0x2018, 0x201D);  // quotes
    p.insert(p.end(), {0x2022, 0x2026, 0x2032, 0x2033});  // bullet, ellipsis, primes
    range(0x2070, 0x207F);                                // superscripts (minus, plus, digits)
    range(0x2080, 0x208E);                                // subscripts
    range(0x2190, 0x2195);                                // arrows
    p.insert(p.end(), {0x2212, 0x221A, 0x221E, 0x2248, 0x2260, 0x2264, 0x2265});
    return p;
  }();
  return points;
}

FontFace::~FontFace() = default;

float FontFace::advance_units(std::uint32_t cp) const {
  int advance = 0, bearing = 0;
  stbtt_GetCodepointHMetrics(&info_->font, static_cast<int>(can_draw(cp) ? cp : '?'), &advance,
                             &bearing);
  return static_cast<float>(advance);
}

TextMetrics FontFace::metrics(float em_px) const {
  TextMetrics m;
  m.face = this;
  m.em = static_cast<float>(baked_em_px(em_px));
  m.scale = stbtt_ScaleForMappingEmToPixels(&info_->font, m.em);
  int asc = 0, desc = 0, gap = 0;
  stbtt_GetFontVMetrics(&info_->font, &asc, &desc, &gap);
  m.ascent = static_cast<float>(asc) * m.scale;
  m.line_height = std::ceil(static_cast<float>(asc - desc + gap) * m.scale);
  m.pad = std::round(m.em * 0.45f);
  m.margin = std::round(m.em * 0.5f);
  return m;
}

// The same product stb_truetype's packer stores as a glyph's xadvance.
float TextMetrics::advance(std::uint32_t cp) const { return scale * face->advance_units(cp); }

float TextMetrics::measure(const std::string& utf8) const {
  float w = 0.0f;
  for (std::uint32_t cp : decode_utf8(utf8)) w += advance(cp);
  return w;
}

std::shared_ptr<const FontFace> hud_font() {
  static const std::shared_ptr<const FontFace> font = FontFace::load(GIMBAL_FONT);
  return font;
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

}  // namespace gd
