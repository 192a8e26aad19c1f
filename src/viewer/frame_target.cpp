#include "viewer/frame_target.h"

#include <glad/gl.h>

#include <algorithm>
#include <stdexcept>

#include "asset/fit.h"
#include "platform/gl_check.h"
#include "platform/glfw_window.h"
#include "platform/png_writer.h"
#include "viewer/screenshot.h"

namespace gd {

namespace {

// Below this a failed allocation is not worth another try: the GL is out of memory.
constexpr int kMinFallbackSide = 256;

RenderLimits query_limits() {
  RenderLimits l;
  GLint viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &l.max_renderbuffer);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &l.max_texture);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
  l.max_viewport = std::min(viewport[0], viewport[1]);
  l.cap = Offscreen::kMaxSide;
  gl_check("querying the framebuffer size limits");
  return l;
}

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

}  // namespace

FrameTarget::FrameTarget(GlfwWindow& window, const Model& model,
                         std::shared_ptr<const FontFace> font)
    : window_(window),
      font_(std::move(font)),
      renderer_(std::make_unique<Renderer>(model, font_)),
      reach_(asset::reach(model)),
      target_(1, 1),
      limits_(query_limits()),
      max_side_(limits_.max_side()) {}

bool FrameTarget::fit() {
  int fb_width = 0, fb_height = 0;
  window_.framebuffer_size(fb_width, fb_height);
  const RenderSize first = render_size(fb_width, fb_height, max_side_);
  if (first.empty()) return false;
  fb_width_ = fb_width;
  fb_height_ = fb_height;
  std::string why = limits_.why(max_side_);
  direct_ = !first.scaled;
  if (direct_) {
    width_ = fb_width;
    height_ = fb_height;
    noted_side_ = 0;
    return true;
  }
  for (RenderSize r = first;; r = render_size(fb_width, fb_height, max_side_)) {
    try {
      target_.resize(r.width, r.height);
      width_ = r.width;
      height_ = r.height;
      break;
    } catch (const std::runtime_error& e) {
      const int side = std::max(r.width, r.height);
      if (side <= kMinFallbackSide) throw;
      max_side_ = side / 2;
      why = std::string("this GL could not allocate ") + size_text(r.width, r.height) + ": " +
            e.what();
    }
  }
  const bool scaled = target_.width() != fb_width || target_.height() != fb_height;
  const int side = scaled ? std::max(target_.width(), target_.height()) : 0;
  if (scaled && side != noted_side_)
    note_ = "drawing at " + size_text(target_.width(), target_.height()) + ", scaled to the " +
            size_text(fb_width, fb_height) + " window (" + why + ")";
  noted_side_ = side;
  return true;
}

std::string FrameTarget::take_note() {
  std::string n;
  n.swap(note_);
  return n;
}

void FrameTarget::draw(const DemoState& s, const Overlay& overlay) {
  if (direct_) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width_, height_);
  } else {
    target_.bind();
  }
  for (const FrameData& f : build_frames(s, *font_, width_, height_, overlay)) renderer_->draw(f);
  gl_check("drawing a frame");
}

std::vector<std::uint8_t> FrameTarget::read_frame() {
  if (!direct_) return target_.read_rgba();
  std::vector<std::uint8_t> rgba(static_cast<size_t>(width_) * static_cast<size_t>(height_) * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  gl_check("reading the window's frame back");
  return rgba;
}

void FrameTarget::present() {
  if (!direct_) target_.blit_to_window(fb_width_, fb_height_);
  window_.swap_buffers();
}

std::string FrameTarget::screenshot(const DemoState& s, Overlay overlay, const std::string& path,
                                    int& next_number) {
  overlay.status.clear();
  fit();  // a key pressed just after a resize: the screenshot has the new size
  // Always offscreen, at the frame's size: the window's back buffer is not read back.
  target_.resize(width_, height_);
  for (const FrameData& f : build_frames(s, *font_, width_, height_, overlay)) renderer_->draw(f);
  gl_check("drawing a screenshot");
  // Opaque as the window shows it: the renderer never leaves alpha below 1.
  const std::vector<std::uint8_t> rgba = target_.read_rgba();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (path != "*") {
    write_png(path, width_, height_, rgba);
    return path;
  }
  return save_numbered_png(".", "gimbal-demo", width_, height_, rgba, next_number);
}

void FrameTarget::replace_model(const Model& model) {
  auto fresh = std::make_unique<Renderer>(model, font_);
  renderer_ = std::move(fresh);
  reach_ = asset::reach(model);
}

}  // namespace gd
