// How large the viewer draws for a window's framebuffer: its own pixel size where the GL can
// draw that, otherwise the largest size with the same shape that it can (the frame is then
// scaled to the window when it is copied there); nothing for a minimised window. Pure: no GL.
#pragma once

#include <string>

namespace gd {

// What the GL can draw into: GL_MAX_RENDERBUFFER_SIZE, GL_MAX_TEXTURE_SIZE, the smaller of
// GL_MAX_VIEWPORT_DIMS (a larger viewport is clamped: the frame would be cut), and our own cap
// (Offscreen::kMaxSide). A value of 0 or less is not a limit.
struct RenderLimits {
  int max_renderbuffer = 0;
  int max_texture = 0;
  int max_viewport = 0;
  int cap = 0;
  int max_side() const;             // the smallest limit; "no limit" is INT_MAX
  std::string why(int side) const;  // "GL_MAX_RENDERBUFFER_SIZE 8192", ... (the one that binds)
};

struct RenderSize {
  int width = 0;  // 0: draw nothing (a minimised window has no pixels)
  int height = 0;
  bool scaled = false;  // smaller than the framebuffer: scaled up when copied to the window
  bool empty() const { return width <= 0 || height <= 0; }
};

// The size to draw a framebuffer of fb_width x fb_height (pixels) at, each side at most
// `max_side` (>= 1): the framebuffer's own size where it fits, else scaled down keeping its
// aspect ratio (each side at least 1).
RenderSize render_size(int fb_width, int fb_height, int max_side);

}  // namespace gd
