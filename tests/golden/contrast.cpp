// The aircraft on a projector: its belly (seen from below) and its canopy (seen from above) stand
// out at least 3:1 in luminance contrast (WCAG's (L1 + 0.05) / (L2 + 0.05), sRGB relative
// luminance) from the background and from the ground grid.
//
//   contrast belly|canopy IMAGE.png LAYOUT.json
//
// The layout (gimbal-demo --print-layout) says where the aircraft is drawn. Belly: the median
// luminance of the pixels there that are not background. Canopy: the median of the bluish ones
// (the canopy is the only blue-grey part; the upper surfaces are neutral grey).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <stb_image.h>
#include <nlohmann/json.hpp>

#include "app/screen/palette.h"
#include "render/frame_data.h"

namespace {

double linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

double luminance(double r, double g, double b) {
  return 0.2126 * linear(r) + 0.7152 * linear(g) + 0.0722 * linear(b);
}

double ratio(double a, double b) { return (std::max(a, b) + 0.05) / (std::min(a, b) + 0.05); }

int fail(const std::string& why) {
  std::fprintf(stderr, "contrast: %s\n", why.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) return fail("usage: contrast belly|canopy IMAGE.png LAYOUT.json");
  const std::string part = argv[1];
  int w = 0, h = 0, n = 0;
  unsigned char* px = stbi_load(argv[2], &w, &h, &n, 3);
  if (!px) return fail(std::string(argv[2]) + ": cannot read PNG");
  std::ifstream in(argv[3]);
  const nlohmann::json layout = nlohmann::json::parse(in, nullptr, false);
  std::vector<int> box;
  if (!layout.is_discarded())
    for (const auto& item : layout["items"])
      if (item["name"] == "aircraft") box = item["rect"].get<std::vector<int>>();
  if (box.size() != 4) return fail(std::string(argv[3]) + ": no aircraft in the layout");

  const glm::vec4 bg = gd::FrameData{}.clear, grid = gd::palette::kGrid;
  const double l_bg = luminance(bg.r, bg.g, bg.b), l_grid = luminance(grid.r, grid.g, grid.b);
  std::vector<double> lum;
  for (int y = std::max(0, box[1]); y < std::min(h, box[3]); ++y)
    for (int x = std::max(0, box[0]); x < std::min(w, box[2]); ++x) {
      const unsigned char* p = px + 3 * (static_cast<size_t>(y) * w + x);
      const double r = p[0] / 255.0, g = p[1] / 255.0, b = p[2] / 255.0;
      const double l = luminance(r, g, b);
      if (ratio(l, l_bg) < 1.2 || ratio(l, l_grid) < 1.2) continue;  // background and grid
      if (part == "canopy" && !(b > r + 0.08 && b > g + 0.04)) continue;
      lum.push_back(l);
    }
  stbi_image_free(px);
  if (lum.size() < 30) return fail(part + ": only " + std::to_string(lum.size()) + " pixels found");
  std::nth_element(lum.begin(), lum.begin() + static_cast<long>(lum.size() / 2), lum.end());
  const double l = lum[lum.size() / 2];
  const double c_bg = ratio(l, l_bg), c_grid = ratio(l, l_grid);
  std::printf(
      "%s: %zu pixels, median luminance %.3f: %.2f:1 against the background, %.2f:1 "
      "against the grid\n",
      part.c_str(), lum.size(), l, c_bg, c_grid);
  return c_bg >= 3.0 && c_grid >= 3.0 ? 0 : fail(part + ": less than 3:1");
}
