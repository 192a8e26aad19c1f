// What the viewer draws into: the window itself where the GL can draw a frame of its size (a copy
// from an offscreen framebuffer cost llvmpipe as much as the frame: 9 of 22 ms at 1280x720), and
// screenshots into an offscreen framebuffer of the same size, so the window shows exactly the
// pixels a screenshot (or --headless) writes. A window larger than the GL can draw
// (viewer/render_size.h) gets the largest frame of its shape that it can draw, offscreen, scaled
// up to the window; a minimised one gets nothing.
#pragma once

#include <memory>
#include <string>

#include "app/screen/frame_builder.h"
#include "asset/model.h"
#include "platform/offscreen.h"
#include "render/renderer.h"
#include "viewer/render_size.h"

namespace gd {

class GlfwWindow;

class FrameTarget {
 public:
  // Draws for `window`, whose context must be current. Throws RenderError, or
  // std::runtime_error from GL.
  FrameTarget(GlfwWindow& window, const Model& model, std::shared_ptr<const FontFace> font);

  // Sizes the frame for the window's framebuffer as it is now; false (draw nothing) when it is
  // empty (minimised). Where the GL cannot allocate a frame that large (GL_OUT_OF_MEMORY), it
  // halves the size until it can; throws only when even a small frame fails.
  bool fit();
  // A line for the lecturer when the frame stopped matching the window ("drawing at 8192x8192,
  // scaled to the 9000x9000 window: ..."), once; "" otherwise.
  std::string take_note();

  void draw(const DemoState& s, const Overlay& overlay);
  // The frame just drawn, before present(): bottom-up RGBA, width() x height() (a recording).
  std::vector<std::uint8_t> read_frame();
  // Copies the frame to the window (scaled to the framebuffer's size at the last fit()), swaps.
  void present();

  // Draws `s` at the window's size (the last one if it is minimised) without the status lines,
  // reads it back and writes it: to `path`, or for "*" to
  // the first free gimbal-demo-NNNN.png in the current folder (from next_number on). Returns the
  // path written; throws OutputError (nothing is left behind then).
  std::string screenshot(const DemoState& s, Overlay overlay, const std::string& path,
                         int& next_number);

  // Draws a new model from now on. Throws RenderError; the old model stays then.
  void replace_model(const Model& model);
  // The model's reach (Overlay::model_reach): the viewer frames the stage by it.
  float model_reach() const { return reach_; }

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  GlfwWindow& window_;
  std::shared_ptr<const FontFace> font_;
  std::unique_ptr<Renderer> renderer_;
  float reach_;
  Offscreen target_;
  RenderLimits limits_;
  int max_side_ = 1;  // limits_.max_side(), lowered after an allocation failed
  int fb_width_ = 1, fb_height_ = 1;
  int width_ = 1, height_ = 1;  // the frame: the window's size, or smaller and scaled up
  bool direct_ = true;          // drawn straight into the window
  int noted_side_ = 0;          // the scaled frame's longer side last noted (0: not scaled)
  std::string note_;
};

}  // namespace gd
