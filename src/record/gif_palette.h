// The 256 colours of an animated GIF. One palette serves the whole file: FFmpeg's GIF encoder
// sends only the changed rectangle of a frame, with unchanged pixels transparent, when every
// frame has the same palette as the first (a frame with its own palette is written whole), and
// that keeps a recording small. Built from the first frame, since a stream cannot look ahead:
// median cut of its colours, plus a coarse uniform cube so that colours that appear later (a
// highlight, a warning in another colour) still land near their own hue.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gd {

class GifPalette {
 public:
  static constexpr int kSize = 256;
  static constexpr int kCubeLevels = 4;  // 4 x 4 x 4 = 64 fixed entries
  static constexpr int kAdaptive = kSize - kCubeLevels * kCubeLevels * kCubeLevels;

  // From `pixels` RGBA pixels (alpha ignored).
  static GifPalette from_pixels(const std::uint8_t* rgba, std::size_t pixels);

  // 0xAARRGGBB with alpha 0xFF, as AV_PIX_FMT_PAL8 stores it.
  const std::array<std::uint32_t, kSize>& argb() const { return argb_; }

  // The entry nearest to a colour (looked up at 6 bits a channel, each bin computed once).
  std::uint8_t index(std::uint8_t r, std::uint8_t g, std::uint8_t b);

  // Maps a bottom-up RGBA image to top-down palette indices, rows `stride` bytes apart.
  void map_image(const std::uint8_t* rgba_bottom_up, int width, int height, std::uint8_t* out,
                 int stride);

 private:
  GifPalette();
  std::array<std::uint32_t, kSize> argb_{};
  std::vector<std::int16_t> bins_;  // 2^18 bins, -1 until first looked up
};

}  // namespace gd
