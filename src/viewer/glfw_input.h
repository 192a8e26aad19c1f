// GLFW events -> inputs (commands and driver actions), through app/verbs/keymap.h. The only file
// that knows GLFW key codes.
#pragma once

#include <bitset>
#include <vector>

#include "app/verbs/keymap.h"
#include "app/verbs/pointer_map.h"

struct GLFWwindow;

namespace gd {

// GLFW_KEY_* -> Key (Key::Unknown for keys the demo does not use). Keypad digits count as digits,
// keypad +/- and '=' (the unshifted '+') as Plus/Minus.
Key key_from_glfw(int glfw_key);
Mods mods_from_glfw(int glfw_mods);

// Installs the window's key, mouse, scroll, resize and refresh callbacks and collects what they
// produce until take() is called. One per window; it must outlive the callbacks (the window).
class InputQueue {
 public:
  explicit InputQueue(GLFWwindow* window);
  ~InputQueue();
  InputQueue(const InputQueue&) = delete;
  InputQueue& operator=(const InputQueue&) = delete;

  // Window coordinates (the cursor's) to view units of the 3D view it grabs (GrabView), or
  // none where nothing is grabbed.
  void set_view_map(PointerMap::ViewMap m) { pointer_.set_view_map(std::move(m)); }

  // The commands since the last call, in the order they happened.
  std::vector<Input> take();
  // Whether the window was resized or uncovered since the last call (redraw).
  bool take_redraw();

 private:
  static void on_key(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void on_button(GLFWwindow* w, int button, int action, int mods);
  static void on_cursor(GLFWwindow* w, double x, double y);
  static void on_scroll(GLFWwindow* w, double dx, double dy);
  static void on_resize(GLFWwindow* w, int width, int height);
  static void on_refresh(GLFWwindow* w);

  GLFWwindow* window_;
  std::vector<Input> queue_;
  bool redraw_ = true;
  PointerMap pointer_;  // the buttons and the cursor -> drag, hover, orbit
  std::bitset<static_cast<size_t>(Key::Count)> down_;  // keys whose press this window saw
};

}  // namespace gd
