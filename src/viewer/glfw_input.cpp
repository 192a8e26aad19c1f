#include "viewer/glfw_input.h"

#include <GLFW/glfw3.h>

namespace gd {

namespace {

InputQueue* queue_of(GLFWwindow* w) {
  return static_cast<InputQueue*>(glfwGetWindowUserPointer(w));
}

}  // namespace

Key key_from_glfw(int k) {
  if (k >= GLFW_KEY_A && k <= GLFW_KEY_Z)
    return static_cast<Key>(static_cast<int>(Key::A) + (k - GLFW_KEY_A));
  if (k >= GLFW_KEY_0 && k <= GLFW_KEY_9)
    return static_cast<Key>(static_cast<int>(Key::Num0) + (k - GLFW_KEY_0));
  if (k >= GLFW_KEY_KP_0 && k <= GLFW_KEY_KP_9)
    return static_cast<Key>(static_cast<int>(Key::Num0) + (k - GLFW_KEY_KP_0));
  switch (k) {
    case GLFW_KEY_SPACE: return Key::Space;
    case GLFW_KEY_ENTER:
    case GLFW_KEY_KP_ENTER: return Key::Enter;
    case GLFW_KEY_ESCAPE: return Key::Escape;
    case GLFW_KEY_TAB: return Key::Tab;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: return Key::Minus;
    case GLFW_KEY_EQUAL:  // '+' is Shift+'=' on most layouts; both make the HUD bigger
    case GLFW_KEY_KP_ADD: return Key::Plus;
    case GLFW_KEY_F1: return Key::F1;
    case GLFW_KEY_HOME: return Key::Home;
    case GLFW_KEY_PAGE_UP: return Key::PageUp;
    case GLFW_KEY_PAGE_DOWN: return Key::PageDown;
    case GLFW_KEY_PERIOD: return Key::Period;
    default: return Key::Unknown;
  }
}

Mods mods_from_glfw(int m) {
  Mods mods;
  mods.shift = (m & GLFW_MOD_SHIFT) != 0;
  mods.ctrl = (m & GLFW_MOD_CONTROL) != 0;
  mods.alt = (m & GLFW_MOD_ALT) != 0;
  return mods;
}

InputQueue::InputQueue(GLFWwindow* window) : window_(window) {
  glfwSetWindowUserPointer(window, this);
  glfwSetKeyCallback(window, on_key);
  glfwSetMouseButtonCallback(window, on_button);
  glfwSetCursorPosCallback(window, on_cursor);
  glfwSetScrollCallback(window, on_scroll);
  glfwSetFramebufferSizeCallback(window, on_resize);
  glfwSetWindowRefreshCallback(window, on_refresh);
}

InputQueue::~InputQueue() {
  glfwSetKeyCallback(window_, nullptr);
  glfwSetMouseButtonCallback(window_, nullptr);
  glfwSetCursorPosCallback(window_, nullptr);
  glfwSetScrollCallback(window_, nullptr);
  glfwSetFramebufferSizeCallback(window_, nullptr);
  glfwSetWindowRefreshCallback(window_, nullptr);
  glfwSetWindowUserPointer(window_, nullptr);
}

std::vector<Input> InputQueue::take() {
  std::vector<Input> out;
  out.swap(queue_);
  return out;
}

bool InputQueue::take_redraw() {
  const bool r = redraw_;
  redraw_ = false;
  return r;
}

void InputQueue::on_key(GLFWwindow* w, int key, int /*scancode*/, int action, int mods) {
  InputQueue* q = queue_of(w);
  const Key k = key_from_glfw(key);
  const size_t i = static_cast<size_t>(k);
  KeyEvent event = KeyEvent::Press;
  if (action == GLFW_RELEASE) {
    // Only a release whose press this window saw: a key held while the window opened does not act.
    if (!q->down_[i]) return;
    event = KeyEvent::Release;
  } else if (action == GLFW_REPEAT) {
    event = KeyEvent::Repeat;
  }
  q->down_[i] = action != GLFW_RELEASE;
  const auto c = map_key(k, mods_from_glfw(mods), event);
  if (c) q->queue_.push_back(*c);
}

namespace {

PointerMap::Button button_of(int glfw_button) {
  switch (glfw_button) {
    case GLFW_MOUSE_BUTTON_LEFT: return PointerMap::Button::Left;
    case GLFW_MOUSE_BUTTON_RIGHT: return PointerMap::Button::Right;
    default: return PointerMap::Button::Other;
  }
}

}  // namespace

void InputQueue::on_button(GLFWwindow* w, int button, int action, int mods) {
  InputQueue* q = queue_of(w);
  glm::dvec2 at(0.0);
  glfwGetCursorPos(w, &at.x, &at.y);
  std::vector<Command> out;
  if (action == GLFW_RELEASE) q->pointer_.release(button_of(button), at, out);
  else q->pointer_.press(button_of(button), (mods & GLFW_MOD_SHIFT) != 0, at, out);
  q->queue_.insert(q->queue_.end(), out.begin(), out.end());
}

void InputQueue::on_cursor(GLFWwindow* w, double x, double y) {
  InputQueue* q = queue_of(w);
  std::vector<Command> out;
  q->pointer_.move({x, y}, out);
  q->queue_.insert(q->queue_.end(), out.begin(), out.end());
}

void InputQueue::on_scroll(GLFWwindow* w, double /*dx*/, double dy) {
  if (dy != 0.0) queue_of(w)->queue_.push_back(scroll_command(dy));
}

void InputQueue::on_resize(GLFWwindow* w, int, int) { queue_of(w)->redraw_ = true; }
void InputQueue::on_refresh(GLFWwindow* w) { queue_of(w)->redraw_ = true; }

}  // namespace gd
