// A GLFW window with a current OpenGL 3.3 core context, behind the same GlContext interface as
// the headless backends. Built only with GLFW (the gimbal_viewer target, src/viewer/); the
// renderer never sees it, only proc_address().
#pragma once

#include <string>

#include "platform/context_backend.h"

struct GLFWwindow;

namespace gd {

// GLFW could not start: no display to open a window on. what() is one line ending in the hint to
// use --headless.
class NoDisplayError : public ContextError {
 public:
  using ContextError::ContextError;
};

class GlfwWindow final : public detail::BackendContext {
 public:
  // Starts GLFW and opens a resizable window of width x height screen units (scaled to the
  // monitor's content scale where the platform asks for that), with a current 3.3 core context,
  // vsync on and GL loaded. Throws NoDisplayError when GLFW cannot start, ContextError when the
  // window or a 3.3 core context cannot be made (the GLFW error is in the message).
  GlfwWindow(int width, int height, const std::string& title);
  ~GlfwWindow() override;
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  GLFWwindow* handle() const { return window_; }
  // In pixels, which is what GL draws; on HiDPI screens larger than the window size.
  void framebuffer_size(int& width, int& height) const;

  GetProcAddress proc_address() const override;
  void swap_buffers() override;

 protected:
  std::string bind() override;
  void unbind() noexcept override;

 private:
  GLFWwindow* window_ = nullptr;
};

// The last error GLFW reported in this process ("" if none), e.g. "X11: The DISPLAY environment
// variable is missing".
std::string glfw_last_error();

}  // namespace gd
