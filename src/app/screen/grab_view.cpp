#include "app/screen/grab_view.h"

#include <utility>
#include <vector>

#include "app/state/drag.h"

namespace gd {

std::optional<glm::dvec2> GrabView::at(const DemoState& s, const FontFace& font,
                                       const Overlay& overlay, int width, int height,
                                       const glm::dvec2& pixel) {
  if (s.mode == Mode::Complex) return std::nullopt;
  const bool dragging = s.drag && s.drag->active;
  if (!dragging || !frame_ || size_ != glm::ivec2(width, height)) {
    std::vector<FrameData> frames = build_frames(s, font, width, height, overlay);
    // Split view: frames[0] is the window's background, [1] the stack half (frame_builder.h).
    const size_t view = s.mode == Mode::Split ? 1 : 0;
    if (frames.size() <= view) return std::nullopt;
    frame_ = std::move(frames[view]);
    size_ = {width, height};
    if (!dragging && (pixel.x < frame_->x || pixel.x >= frame_->x + frame_->width))
      return std::nullopt;
  }
  // Both halves of a split view span the frame's height: only x is offset.
  return view_point_at(*frame_, pixel - glm::dvec2(frame_->x, 0.0));
}

}  // namespace gd
