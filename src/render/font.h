// A font face baked into a coverage atlas with stb_truetype (CPU only; the renderer uploads it).
// Deterministic: the same font file and size give the same pixels. Sizes and advances are those
// of text/font_face.h, which the frame builder lays text out with.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "text/font_face.h"

namespace gd {

struct GlyphQuad {
  glm::vec2 p0, p1;  // pixels, y down
  glm::vec2 uv0, uv1;
};

class FontAtlas {
 public:
  // Bakes the face's drawable code points at baked_em_px(em_px). Throws std::runtime_error
  // naming the font when the atlas cannot be packed.
  FontAtlas(const FontFace& face, float em_px);

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }
  // Frees the pixels once a texture holds them (the glyph boxes stay for layout).
  void release_pixels() { std::vector<std::uint8_t>().swap(pixels_); }
  const TextMetrics& metrics() const { return metrics_; }
  glm::vec2 solid_uv() const;  // a texel block of full coverage, for panels

  // Appends quads for a UTF-8 string with its baseline starting at (x, y); returns the advance.
  // Characters the face cannot draw are drawn as '?'.
  float layout(const std::string& utf8, float x, float y, std::vector<GlyphQuad>& out) const;

 private:
  struct Glyph {
    std::uint16_t x0, y0, x1, y1;
    float xoff, yoff, xadvance, xoff2, yoff2;
  };
  int width_ = 0, height_ = 0, packed_height_ = 0;
  size_t glyph_index(std::uint32_t code_point) const;  // '?' for one the face cannot draw

  TextMetrics metrics_;
  const FontFace* face_;
  std::vector<std::uint8_t> pixels_;
  std::vector<Glyph> glyphs_;  // in the order of face_->drawable()
};

}  // namespace gd
