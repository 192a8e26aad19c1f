#include "platform/offscreen.h"

#include <glad/gl.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "platform/gl_check.h"

namespace gd {
namespace {

std::string size_text(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

std::string framebuffer_status_name(GLenum status) {
#define GD_NAME(e) \
  { e, #e }
  static const struct {
    GLenum code;
    const char* name;
  } names[] = {
      GD_NAME(GL_FRAMEBUFFER_COMPLETE),
      GD_NAME(GL_FRAMEBUFFER_UNDEFINED),
      GD_NAME(GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT),
      GD_NAME(GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT),
      GD_NAME(GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER),
      GD_NAME(GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER),
      GD_NAME(GL_FRAMEBUFFER_UNSUPPORTED),
      GD_NAME(GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE),
      GD_NAME(GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS),
  };
#undef GD_NAME
  for (const auto& n : names) {
    if (n.code == status) return n.name;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "framebuffer status 0x%04X", status);
  return buf;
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

Offscreen::~Offscreen() {
  release();
}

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
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width_) *
                                   static_cast<std::size_t>(height_) * 4);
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
