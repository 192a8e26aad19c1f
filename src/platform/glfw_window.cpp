#include "platform/glfw_window.h"

#include <glad/gl.h>
// After glad; CMake defines GLFW_INCLUDE_NONE so GLFW brings no GL header of its own.
#include <GLFW/glfw3.h>

#include <mutex>

#include "platform/x11_display_lost.h"

namespace gd {

namespace {

std::mutex error_mutex;
std::string last_error;

void on_glfw_error(int /*code*/, const char* description) {
  std::lock_guard<std::mutex> lock(error_mutex);
  last_error = description ? description : "unknown GLFW error";
}

}  // namespace

std::string glfw_last_error() {
  std::lock_guard<std::mutex> lock(error_mutex);
  return last_error;
}

GlfwWindow::GlfwWindow(int width, int height, const std::string& title)
    : BackendContext("glfw", "GLFW window") {
  glfwSetErrorCallback(on_glfw_error);
  if (glfwInit() != GLFW_TRUE) {
    const std::string why = glfw_last_error();
    throw NoDisplayError("no display (" + (why.empty() ? "glfwInit failed" : why) +
                         "): use --headless --out FILE.png");
  }
  exit_when_display_is_lost();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);  // macOS gives core only this way
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // X11/Windows HiDPI: the window grows
  // No multisampling: the window shows the same pixels as the headless goldens and screenshots.
  glfwWindowHint(GLFW_SAMPLES, 0);
  // Nothing uses a stencil buffer; without one llvmpipe writes depth without keeping stencil bits.
  glfwWindowHint(GLFW_STENCIL_BITS, 0);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (window_ == nullptr) {
    const std::string why = glfw_last_error();
    glfwTerminate();
    throw ContextError("glfw: cannot open a window with an OpenGL 3.3 core context (" +
                       (why.empty() ? "glfwCreateWindow failed" : why) +
                       "): use --headless --out FILE.png");
  }
  try {
    if (const std::string why = try_bind_current(); !why.empty())
      throw ContextError("glfw: " + why);
    load_gl(*this, "glfw");  // through glfwGetProcAddress, as the headless contexts do theirs
    glfwSwapInterval(1);     // vsync (no effect under Xvfb: the viewer only draws on change)
  } catch (...) {
    release_if_current();
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw;
  }
}

GlfwWindow::~GlfwWindow() {
  release_if_current();
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void GlfwWindow::framebuffer_size(int& width, int& height) const {
  glfwGetFramebufferSize(window_, &width, &height);
}

GetProcAddress GlfwWindow::proc_address() const { return &glfwGetProcAddress; }

void GlfwWindow::swap_buffers() { glfwSwapBuffers(window_); }

std::string GlfwWindow::bind() {
  glfwMakeContextCurrent(window_);
  if (glfwGetCurrentContext() != window_)
    return "glfwMakeContextCurrent failed: " + glfw_last_error();
  return "";
}

void GlfwWindow::unbind() noexcept { glfwMakeContextCurrent(nullptr); }

}  // namespace gd
