// A TrueType font baked into a coverage atlas with stb_truetype (CPU only; the renderer uploads
// it). Deterministic: the same font file and size give the same pixels.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace gd {

struct GlyphQuad {
  glm::vec2 p0, p1;    // pixels, y down
  glm::vec2 uv0, uv1;
};

class FontAtlas {
 public:
  // Reads the .ttf and bakes code points 32..255 at `em_px` pixels per em. Throws
  // std::runtime_error naming the file when it cannot be read or parsed.
  FontAtlas(const std::vector<std::uint8_t>& ttf, const std::string& name, float em_px);

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }
  float em() const { return em_; }
  float ascent() const { return ascent_; }
  float line_height() const { return line_height_; }
  glm::vec2 solid_uv() const;  // a texel block of full coverage, for panels

  // Appends quads for a UTF-8 string with its baseline starting at (x, y); returns the advance.
  // Characters outside Latin-1 are drawn as '?'.
  float layout(const std::string& utf8, float x, float y, std::vector<GlyphQuad>& out) const;
  float measure(const std::string& utf8) const;

 private:
  struct Glyph {
    std::uint16_t x0, y0, x1, y1;
    float xoff, yoff, xadvance, xoff2, yoff2;
  };
  int width_ = 0, height_ = 0, packed_height_ = 0;
  float em_ = 0, ascent_ = 0, line_height_ = 0;
  std::vector<std::uint8_t> pixels_;
  std::vector<Glyph> glyphs_;  // code points 32..255
};

std::vector<std::uint8_t> read_font_file(const std::string& path);  // throws naming the path

// Decodes UTF-8 to code points; invalid bytes become U+FFFD.
std::vector<std::uint32_t> decode_utf8(const std::string& s);

}  // namespace gd
