// GL 3.3 core renderer. It draws a FrameData into the framebuffer that is bound, and knows
// nothing of windows, EGL or OSMesa: a current context with glad loaded is its precondition.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "asset/model.h"
#include "render/frame_data.h"
#include "text/font_face.h"

namespace gd {

class Renderer {
 public:
  // Uploads the model and the generated shapes, compiles the shaders; HUD text is drawn in
  // `font`, the face the frame builder measured it with. Throws RenderError (with the info log).
  Renderer(const Model& model, std::shared_ptr<const FontFace> font);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  void draw(const FrameData& frame);
  // Text sizes baked into atlases now: those of the last frame, and at most a few more.
  size_t text_atlases() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gd
