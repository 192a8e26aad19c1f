// A current OpenGL 3.3 core context behind one small interface. The renderer is only ever handed
// proc_address(); it never sees EGL, OSMesa or GLFW.
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace gd {

using GlProc = void (*)();
using GetProcAddress = GlProc (*)(const char* name);

enum class Backend { Auto, Egl, Osmesa };

const char* backend_name(Backend backend);                    // "auto", "egl", "osmesa"
std::optional<Backend> parse_backend(std::string_view name);  // inverse of backend_name

// Thrown when no context can be made; what() is one line with the backend and the reason.
class ContextError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void make_current() = 0;
  virtual GetProcAddress proc_address() const = 0;
  virtual void swap_buffers() {}
  virtual std::string description() const = 0;  // e.g. "EGL surfaceless (llvmpipe, 4.5 core)"
};

// Creates a headless context, makes it current and loads GL through glad. Auto tries EGL, then
// OSMesa. Throws ContextError (a backend not built in is an error, not a silent fallback).
std::unique_ptr<GlContext> create_headless_context(Backend backend);

}  // namespace gd
