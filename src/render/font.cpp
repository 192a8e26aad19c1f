#include "render/font.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <stb_truetype.h>  // implemented in text/font_face.cpp

namespace gd {

namespace {
constexpr int kSolidRows = 4;
constexpr int kColumns = 16;
}  // namespace

FontAtlas::FontAtlas(const FontFace& face, float em_px)
    : metrics_(face.metrics(em_px)), face_(&face) {
  const float em = metrics_.em;
  const std::string& name = face.name();
  const std::vector<std::uint8_t>& ttf = face.ttf();

  // Sixteen glyph cells a row, as many rows as the face's glyphs need, rounded up to 64 pixels.
  std::vector<int> code_points(face.drawable().begin(), face.drawable().end());
  const int count = static_cast<int>(code_points.size());
  const int cell = static_cast<int>(std::ceil(em * 1.3f)) + 2;
  width_ = ((cell * kColumns + 63) / 64) * 64;
  // Never a power of two (the height, packed rows + kSolidRows, is none either): llvmpipe
  // compiles the text shader again for each power-of-two class of texture it samples, and the
  // labels' and the HUD's atlases differ in size.
  if ((width_ & (width_ - 1)) == 0) width_ += 64;
  packed_height_ = ((cell * ((count + kColumns - 1) / kColumns) + 63) / 64) * 64;
  height_ = packed_height_ + kSolidRows;
  pixels_.assign(static_cast<size_t>(width_) * static_cast<size_t>(height_), 0);

  std::vector<stbtt_packedchar> chars(static_cast<size_t>(count));
  stbtt_pack_range range{};
  range.font_size = STBTT_POINT_SIZE(em);
  range.array_of_unicode_codepoints = code_points.data();
  range.num_chars = count;
  range.chardata_for_range = chars.data();
  stbtt_pack_context pc;
  if (!stbtt_PackBegin(&pc, pixels_.data(), width_, packed_height_, width_, 1, nullptr))
    throw std::runtime_error(name + ": cannot start packing the font atlas");
  stbtt_PackSetOversampling(&pc, 1, 1);  // no oversampling: exact, deterministic coverage
  const int ok = stbtt_PackFontRanges(&pc, ttf.data(), 0, &range, 1);
  stbtt_PackEnd(&pc);
  if (!ok) throw std::runtime_error(name + ": font atlas too small for size " + std::to_string(em));
  // Rows below the packed area are solid: panels sample them.
  for (size_t i = static_cast<size_t>(width_) * static_cast<size_t>(packed_height_);
       i < pixels_.size(); ++i)
    pixels_[i] = 255;
  glyphs_.reserve(chars.size());
  for (const stbtt_packedchar& c : chars)
    glyphs_.push_back({c.x0, c.y0, c.x1, c.y1, c.xoff, c.yoff, c.xadvance, c.xoff2, c.yoff2});
}

size_t FontAtlas::glyph_index(std::uint32_t cp) const {
  const std::vector<std::uint32_t>& all = face_->drawable();
  auto it = std::lower_bound(all.begin(), all.end(), cp);
  if (it == all.end() || *it != cp) it = std::lower_bound(all.begin(), all.end(), '?');
  return static_cast<size_t>(it - all.begin());
}

glm::vec2 FontAtlas::solid_uv() const {
  return {0.5f / static_cast<float>(width_),
          (static_cast<float>(packed_height_) + kSolidRows * 0.5f) / static_cast<float>(height_)};
}

float FontAtlas::layout(const std::string& utf8, float x, float y,
                        std::vector<GlyphQuad>& out) const {
  const float x_start = x;
  const float iw = 1.0f / static_cast<float>(width_), ih = 1.0f / static_cast<float>(height_);
  for (std::uint32_t cp : decode_utf8(utf8)) {
    const Glyph& g = glyphs_[glyph_index(cp)];
    // Snap the pen to whole pixels so glyphs are sampled texel for texel.
    const float px = std::round(x), py = std::round(y);
    if (g.x1 > g.x0) {
      out.push_back({{px + g.xoff, py + g.yoff},
                     {px + g.xoff2, py + g.yoff2},
                     {g.x0 * iw, g.y0 * ih},
                     {g.x1 * iw, g.y1 * ih}});
    }
    x += g.xadvance;
  }
  return x - x_start;
}

}  // namespace gd
