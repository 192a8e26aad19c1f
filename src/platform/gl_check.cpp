#include "platform/gl_check.h"

#include "platform/enum_names.h"

#include <glad/gl.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <stdexcept>

namespace gd {
namespace {

std::atomic<int> debug_errors{0};
std::atomic<int> debug_errors_reported{0};  // debug_errors at the last gl_check
std::atomic<bool> debug_fatal{false};
std::mutex debug_mutex;
std::string debug_last;

void GLAD_API_PTR on_debug_message(GLenum /*source*/, GLenum type, GLuint /*id*/,
                                   GLenum /*severity*/, GLsizei length, const GLchar* message,
                                   const void* /*user*/) {
  if (type != GL_DEBUG_TYPE_ERROR) return;
  std::string text =
      length >= 0 ? std::string(message, static_cast<std::size_t>(length)) : std::string(message);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  {
    std::lock_guard<std::mutex> lock(debug_mutex);
    debug_last = text;
  }
  ++debug_errors;
  if (debug_fatal) {
    // No throwing here: the callback runs inside the driver's C code.
    std::fprintf(stderr, "GL debug error (fatal): %s\n", text.c_str());
    std::abort();
  }
}

}  // namespace

std::string gl_error_name(unsigned int error) {
  static const EnumName names[] = {
      GD_ENUM_NAME(GL_NO_ERROR),        GD_ENUM_NAME(GL_INVALID_ENUM),
      GD_ENUM_NAME(GL_INVALID_VALUE),   GD_ENUM_NAME(GL_INVALID_OPERATION),
      GD_ENUM_NAME(GL_OUT_OF_MEMORY),   GD_ENUM_NAME(GL_INVALID_FRAMEBUFFER_OPERATION),
      GD_ENUM_NAME(GL_STACK_UNDERFLOW), GD_ENUM_NAME(GL_STACK_OVERFLOW),
      {0x0507, "GL_CONTEXT_LOST"},  // GL 4.5; not in our 3.3 core headers
  };
  return enum_name(names, error, "GL error");
}

void gl_check(const char* where) {
  std::string errors;
  // Bounded: each distinct error flag is returned once, but a lost context may keep reporting.
  for (int i = 0; i < 16; ++i) {
    const GLenum e = glGetError();
    if (e == GL_NO_ERROR) break;
    if (!errors.empty()) errors += ", ";
    errors += gl_error_name(e);
  }
  const int recorded = debug_errors;
  const bool new_debug_message = recorded != debug_errors_reported;
  debug_errors_reported = recorded;
  if (errors.empty()) return;
  std::string what = "GL error " + errors + " after " + where;
  if (new_debug_message) what += " (debug: " + gl_debug_last_message() + ")";
  throw std::runtime_error(what);
}

bool enable_gl_debug_output(bool fatal) {
  if (!GLAD_GL_KHR_debug) return false;
  debug_fatal = fatal;
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);  // report on the thread and inside the failing call
  glDebugMessageCallback(&on_debug_message, nullptr);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_NOTIFICATION, 0, nullptr,
                        GL_FALSE);
  return true;
}

void enable_gl_debug_from_environment() {
  const char* debug = std::getenv("GIMBAL_GL_DEBUG");
  if (debug == nullptr || std::string(debug) != "1") return;
  if (!enable_gl_debug_output(true))
    throw std::runtime_error("GIMBAL_GL_DEBUG=1, but this GL context has no KHR_debug");
}

int gl_debug_error_count() { return debug_errors; }

std::string gl_debug_last_message() {
  std::lock_guard<std::mutex> lock(debug_mutex);
  return debug_last;
}

void gl_debug_reset() {
  std::lock_guard<std::mutex> lock(debug_mutex);
  debug_last.clear();
  debug_errors = 0;
  debug_errors_reported = 0;
}

}  // namespace gd
