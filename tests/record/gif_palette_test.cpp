// The GIF palette (record/gif_palette.h): exact where a picture has few colours, close where it
// has many, and a colour that appears after the first frame still lands near its hue.
#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#include "record/gif_palette.h"

namespace gd {
namespace {

std::vector<std::uint8_t> pixels(const std::vector<std::array<int, 3>>& colours, int each) {
  std::vector<std::uint8_t> p;
  for (const auto& c : colours)
    for (int i = 0; i < each; ++i)
      p.insert(p.end(), {std::uint8_t(c[0]), std::uint8_t(c[1]), std::uint8_t(c[2]), 255});
  return p;
}

std::array<int, 3> rgb(std::uint32_t argb) {
  return {int((argb >> 16) & 0xFF), int((argb >> 8) & 0xFF), int(argb & 0xFF)};
}

int worst_error(GifPalette& pal, int r, int g, int b) {
  const std::array<int, 3> got =
      rgb(pal.argb()[pal.index(std::uint8_t(r), std::uint8_t(g), std::uint8_t(b))]);
  return std::max({std::abs(got[0] - r), std::abs(got[1] - g), std::abs(got[2] - b)});
}

TEST(GifPalette, FewColoursComeOutExactly) {
  const std::vector<std::array<int, 3>> colours = {
      {23, 26, 33}, {213, 94, 0}, {0, 158, 115}, {86, 180, 233}, {240, 228, 66}};
  std::vector<std::uint8_t> p = pixels(colours, 50);
  GifPalette pal = GifPalette::from_pixels(p.data(), p.size() / 4);
  for (const auto& c : colours) EXPECT_EQ(worst_error(pal, c[0], c[1], c[2]), 0);
}

TEST(GifPalette, AGreyRampStaysClose) {
  std::vector<std::array<int, 3>> ramp;
  for (int v = 0; v < 256; ++v) ramp.push_back({v, v, v});
  std::vector<std::uint8_t> p = pixels(ramp, 3);
  GifPalette pal = GifPalette::from_pixels(p.data(), p.size() / 4);
  for (int v = 0; v < 256; ++v) EXPECT_LE(worst_error(pal, v, v, v), 4) << v;
}

TEST(GifPalette, ALaterColourLandsOnTheCube) {
  std::vector<std::uint8_t> p = pixels({{20, 20, 30}, {200, 200, 200}}, 10);
  GifPalette pal = GifPalette::from_pixels(p.data(), p.size() / 4);
  // A saturated yellow that the first frame did not have: within one cube step (85 / 2 + a bin).
  EXPECT_LE(worst_error(pal, 240, 228, 66), 45);
}

TEST(GifPalette, MapsBottomUpRowsTopDown) {
  // 1 x 2, bottom-up: row 0 (bottom) red, row 1 (top) blue.
  const std::vector<std::uint8_t> img = {255, 0, 0, 255, 0, 0, 255, 255};
  GifPalette pal = GifPalette::from_pixels(img.data(), 2);
  std::uint8_t out[2] = {0, 0};
  pal.map_image(img.data(), 1, 2, out, 1);
  EXPECT_EQ(rgb(pal.argb()[out[0]]), (std::array<int, 3>{0, 0, 255}));
  EXPECT_EQ(rgb(pal.argb()[out[1]]), (std::array<int, 3>{255, 0, 0}));
}

}  // namespace
}  // namespace gd
