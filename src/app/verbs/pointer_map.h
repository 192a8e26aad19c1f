// The mouse (and the page's one-finger touch) on the 3D view -> commands: one map for the
// desktop window (viewer/glfw_input.cpp) and the web page (web/web_app.cpp).
//   left button (or one finger)  grabs: `drag` press, moves and release where the view map
//                                gives a point (a ring, else the arcball); hover when no button
//   right button, Shift + left   orbits the camera (`orbit`), by the cursor's move in pixels
// The wheel (and a pinch) is scroll_command (keymap.h).
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "app/verbs/command.h"

namespace gd {

class PointerMap {
 public:
  // A cursor position (the caller's pixels) to view units of the 3D view it grabs, or none
  // where nothing is grabbed (split view's quaternion half, complex mode).
  using ViewMap = std::function<std::optional<glm::dvec2>(const glm::dvec2& at)>;
  enum class Button { Left, Right, Other };

  PointerMap() = default;
  explicit PointerMap(ViewMap m) : view_map_(std::move(m)) {}
  void set_view_map(ViewMap m) { view_map_ = std::move(m); }

  // Each appends the commands the event makes to `out`.
  void press(Button b, bool shift, const glm::dvec2& at, std::vector<Command>& out);
  void release(Button b, const glm::dvec2& at, std::vector<Command>& out);
  void move(const glm::dvec2& at, std::vector<Command>& out);

 private:
  ViewMap view_map_;
  bool grabbing_ = false, orbiting_ = false;
  glm::dvec2 last_{0.0};
};

}  // namespace gd
