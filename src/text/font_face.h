// The HUD font's metrics on the CPU: one object that the frame builder (text widths, line
// heights, where each panel goes) and the renderer (the glyph atlas it bakes) both read, so that
// text is placed by the font's own numbers. No GL here.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace gd {

class FontFace;

// The font at one size. Sizes are baked at whole pixels (baked_em_px), as the atlas is.
struct TextMetrics {
  const FontFace* face = nullptr;
  float em = 0.0f;           // pixels per em
  float ascent = 0.0f;       // baseline below the top of a line
  float line_height = 0.0f;  // whole pixels
  float pad = 0.0f;          // a HUD panel's padding around its text
  float margin = 0.0f;       // a HUD panel's distance from the frame's edge
  float scale = 0.0f;        // font units to pixels

  // Advance of one code point (a character the font cannot draw advances as '?').
  float advance(std::uint32_t code_point) const;
  // Width of a UTF-8 string: the sum of the advances, in order (as the atlas lays it out).
  float measure(const std::string& utf8) const;
  // Height of a panel of `lines` lines with its padding (not its margin).
  float panel_height(size_t lines) const {
    return static_cast<float>(lines) * line_height + 2 * pad;
  }
};

// The whole-pixel em size a request is baked at (at least 6 px).
int baked_em_px(float em_px);

class FontFace {
 public:
  // Reads and parses a TrueType file; throws std::runtime_error naming the file.
  static std::shared_ptr<const FontFace> load(const std::string& path);
  FontFace(std::vector<std::uint8_t> ttf, std::string name);
  ~FontFace();
  FontFace(const FontFace&) = delete;
  FontFace& operator=(const FontFace&) = delete;

  const std::vector<std::uint8_t>& ttf() const { return ttf_; }
  const std::string& name() const { return name_; }
  TextMetrics metrics(float em_px) const;
  // The code points the HUD draws: those of hud_code_points() this face has a glyph for, in
  // ascending order. Anything else is shown as '?' (and a script refuses it:
  // app/verbs/verb_args.h).
  const std::vector<std::uint32_t>& drawable() const { return drawable_; }
  bool can_draw(std::uint32_t code_point) const;
  float advance_units(std::uint32_t code_point) const;  // in font units

 private:
  struct Info;
  std::vector<std::uint8_t> ttf_;
  std::string name_;
  std::unique_ptr<Info> info_;
  std::vector<std::uint32_t> drawable_;
};

// What the HUD asks a face for: ASCII and Latin-1 (degree sign, middle dot, superscript one),
// Greek, dashes, quotes and primes, superscripts, arrows, the minus sign and a few relations.
const std::vector<std::uint32_t>& hud_code_points();

// The bundled HUD font (GIMBAL_FONT, from fonts-dejavu-core), loaded once.
std::shared_ptr<const FontFace> hud_font();

// Decodes UTF-8 to code points; invalid bytes become U+FFFD.
std::vector<std::uint32_t> decode_utf8(const std::string& s);

}  // namespace gd
