// An offscreen render target: a framebuffer object with an RGBA8 colour and a DEPTH_COMPONENT24
// renderbuffer (no stencil: nothing uses one, and llvmpipe then writes depth without keeping
// stencil bits), no MSAA. Both headless backends draw here; so can a window for screenshots.
#pragma once

#include <cstdint>
#include <vector>

namespace gd {

class Offscreen {
 public:
  static constexpr int kMaxSide = 8192;

  // Throws std::invalid_argument, before any GL call, unless 1 <= width, height <= kMaxSide.
  static void validate_size(int width, int height);

  // Needs a current GL 3.3 context with GL loaded, here and in every member (the destructor
  // included). Throws std::invalid_argument for a bad size, std::runtime_error if the framebuffer
  // is incomplete ("... GL_FRAMEBUFFER_UNSUPPORTED") or GL fails (e.g. GL_OUT_OF_MEMORY).
  Offscreen(int width, int height);
  ~Offscreen();
  Offscreen(const Offscreen&) = delete;
  Offscreen& operator=(const Offscreen&) = delete;

  // Binds the framebuffer for drawing and reading and sets the viewport to all of it.
  void bind() const;
  // Reallocates the storage if the size differs (contents are then undefined); same errors as the
  // constructor. Leaves the framebuffer bound.
  void resize(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }

  // width * height * 4 bytes, RGBA, rows bottom-up as GL gives them (row 0 is the bottom of the
  // image), with `height` bytes of spare capacity for write_png. Leaves the read-framebuffer
  // binding and pack state as they were.
  std::vector<std::uint8_t> read_rgba() const;

  // Copies the image into the default framebuffer (a window's back buffer) of that size, scaled
  // if the sizes differ. Leaves the default framebuffer bound for drawing.
  void blit_to_window(int window_width, int window_height) const;

 private:
  void allocate(int width, int height);
  void release();

  int width_ = 0;
  int height_ = 0;
  unsigned int fbo_ = 0;
  unsigned int color_ = 0;
  unsigned int depth_ = 0;
};

}  // namespace gd
