#include "platform/offscreen.h"

#include <glad/gl.h>

#include <stdexcept>
#include <string>

#include "platform/enum_names.h"
#include "platform/gl_check.h"

namespace gd {
namespace {

std::string size_text(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

std::string framebuffer_status_name(GLenum status) {
  static const EnumName names[] = {
      GD_ENUM_NAME(GL_FRAMEBUFFER_COMPLETE),
      GD_ENUM_NAME(GL_FRAMEBUFFER_UNDEFINED),
      GD_ENUM_NAME(GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT),
      GD_ENUM_NAME(GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT),
      GD_ENUM_NAME(GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER),
      GD_ENUM_NAME(GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER),
      GD_ENUM_NAME(GL_FRAMEBUFFER_UNSUPPORTED),
      GD_ENUM_NAME(GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE),
      GD_ENUM_NAME(GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS),
  };
  return enum_name(names, status, "framebuffer status");
}

}  // namespace

void Offscreen::validate_size(int width, int height) {
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide) {
    throw std::invalid_argument("offscreen size " + size_text(width, height) +
                                ": each side must be 1.." + std::to_string(kMaxSide));
  }
}

Offscreen::Offscreen(int width, int height) {
  validate_size(width, height);
  glGenFramebuffers(1, &fbo_);
  glGenRenderbuffers(1, &color_);
  glGenRenderbuffers(1, &depth_);
  try {
    allocate(width, height);
  } catch (...) {
    release();
    throw;
  }
}

Offscreen::~Offscreen() { release(); }

void Offscreen::release() {
  // Deleting a bound framebuffer rebinds the default one, as the spec says.
  if (fbo_ != 0) glDeleteFramebuffers(1, &fbo_);
  if (color_ != 0) glDeleteRenderbuffers(1, &color_);
  if (depth_ != 0) glDeleteRenderbuffers(1, &depth_);
  fbo_ = color_ = depth_ = 0;
}

void Offscreen::allocate(int width, int height) {
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width > max_size || height > max_size) {
    throw std::runtime_error("offscreen size " + size_text(width, height) +
                             ": larger than this GL's GL_MAX_RENDERBUFFER_SIZE " +
                             std::to_string(max_size));
  }
  const std::string what = "allocating the " + size_text(width, height) + " offscreen framebuffer";
  gl_check(("before " + what).c_str());

  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);

  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  gl_check(what.c_str());  // GL_OUT_OF_MEMORY shows up here
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error(what + ": incomplete, " + framebuffer_status_name(status));
  }
  width_ = width;
  height_ = height;
  glViewport(0, 0, width_, height_);
}

void Offscreen::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
}

void Offscreen::resize(int width, int height) {
  validate_size(width, height);
  if (width == width_ && height == height_) {
    bind();
    return;
  }
  const int old_width = width_, old_height = height_;
  try {
    allocate(width, height);
  } catch (...) {
    try {
      allocate(old_width, old_height);  // keep the old size usable
    } catch (...) {
    }
    throw;
  }
}

std::vector<std::uint8_t> Offscreen::read_rgba() const {
  // `height` bytes of spare capacity let write_png insert PNG's per-row filter bytes in place.
  std::vector<std::uint8_t> pixels;
  pixels.reserve(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4 +
                 static_cast<std::size_t>(height_));
  pixels.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4);
  GLint old_read_fbo = 0, old_pack_buffer = 0, old_alignment = 4, old_row_length = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &old_read_fbo);
  glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &old_pack_buffer);
  glGetIntegerv(GL_PACK_ALIGNMENT, &old_alignment);
  glGetIntegerv(GL_PACK_ROW_LENGTH, &old_row_length);

  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);  // else glReadPixels would write into that buffer
  glPixelStorei(GL_PACK_ALIGNMENT, 1);    // rows are 4 * width bytes, packed
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());

  glPixelStorei(GL_PACK_ROW_LENGTH, old_row_length);
  glPixelStorei(GL_PACK_ALIGNMENT, old_alignment);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, static_cast<GLuint>(old_pack_buffer));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(old_read_fbo));
  gl_check("glReadPixels from the offscreen framebuffer");
  return pixels;
}

}  // namespace gd

namespace gd {

void Offscreen::blit_to_window(int window_width, int window_height) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  // Same size: an exact copy, so the window shows the pixels a screenshot writes. Otherwise the
  // image is scaled to fill the window.
  const GLenum filter = window_width == width_ && window_height == height_ ? GL_NEAREST : GL_LINEAR;
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, window_width, window_height, GL_COLOR_BUFFER_BIT,
                    filter);
  gl_check("copying the frame to the window");
}

}  // namespace gd
