#include "viewer/render_size.h"

#include <algorithm>
#include <climits>
#include <cmath>

namespace gd {

int RenderLimits::max_side() const {
  int side = INT_MAX;
  for (int v : {max_renderbuffer, max_texture, max_viewport, cap})
    if (v > 0) side = std::min(side, v);
  return side;
}

std::string RenderLimits::why(int side) const {
  if (max_renderbuffer > 0 && max_renderbuffer == side)
    return "GL_MAX_RENDERBUFFER_SIZE " + std::to_string(side);
  if (max_texture > 0 && max_texture == side) return "GL_MAX_TEXTURE_SIZE " + std::to_string(side);
  if (max_viewport > 0 && max_viewport == side)
    return "GL_MAX_VIEWPORT_DIMS " + std::to_string(side);
  return "at most " + std::to_string(side) + " pixels a side";
}

RenderSize render_size(int fb_width, int fb_height, int max_side) {
  RenderSize r;
  if (fb_width <= 0 || fb_height <= 0) return r;
  max_side = std::max(1, max_side);
  if (fb_width <= max_side && fb_height <= max_side) {
    r.width = fb_width;
    r.height = fb_height;
    return r;
  }
  const double scale = static_cast<double>(max_side) / std::max(fb_width, fb_height);
  const auto side = [&](int v) {
    return std::clamp(static_cast<int>(std::lround(v * scale)), 1, max_side);
  };
  r.width = side(fb_width);
  r.height = side(fb_height);
  r.scaled = true;
  return r;
}

}  // namespace gd
