// Where a cursor lies in the 3D view that it grabs (view units, app/state/drag.h), for the
// desktop window and the web page alike: the single view, or split view's stack half.
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "app/screen/frame_builder.h"
#include "app/state/state.h"
#include "render/frame_data.h"
#include "text/font_face.h"

namespace gd {

class GrabView {
 public:
  // `pixel`: framebuffer pixels from the top left of a `width` x `height` frame. None over split
  // view's quaternion half, and in complex mode (nothing there is grabbed). While a drag is on,
  // the frame of its press is kept: the HUD gains the drag's lines and the stage may move aside,
  // but the drag's points stay in one frame, as a script's `drag` has them.
  std::optional<glm::dvec2> at(const DemoState& s, const FontFace& font, const Overlay& overlay,
                               int width, int height, const glm::dvec2& pixel);

 private:
  std::optional<FrameData> frame_;
  glm::ivec2 size_{0};  // the frame size frame_ was built for
};

}  // namespace gd
