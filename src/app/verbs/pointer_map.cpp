#include "app/verbs/pointer_map.h"

#include "app/verbs/keymap.h"

namespace gd {

void PointerMap::press(Button b, bool shift, const glm::dvec2& at, std::vector<Command>& out) {
  last_ = at;
  if (b == Button::Right || (b == Button::Left && shift)) {
    orbiting_ = true;
    return;
  }
  if (b != Button::Left || grabbing_ || !view_map_) return;
  if (const auto p = view_map_(at)) {
    grabbing_ = true;
    out.push_back(grab_command(GrabStep::Press, *p));
  }
}

void PointerMap::release(Button b, const glm::dvec2& at, std::vector<Command>& out) {
  last_ = at;
  // The release's point is not used: a drag ends where its last move took it.
  if (grabbing_ && b == Button::Left)
    out.push_back(grab_command(GrabStep::Release, glm::dvec2(0.5)));
  if (b == Button::Left) grabbing_ = false;
  orbiting_ = false;
}

void PointerMap::move(const glm::dvec2& at, std::vector<Command>& out) {
  const glm::dvec2 d = at - last_;
  last_ = at;
  if (d.x == 0.0 && d.y == 0.0) return;
  if (orbiting_) {
    out.push_back(drag_command(d.x, d.y));
    return;
  }
  if (!view_map_) return;
  const auto p = view_map_(at);
  // Off the grabbable view nothing is lit; a drag that leaves it goes on from its last point.
  if (!p) {
    if (!grabbing_) out.push_back(hover_command(std::nullopt));
    return;
  }
  out.push_back(grabbing_ ? grab_command(GrabStep::Move, *p) : hover_command(*p));
}

}  // namespace gd
