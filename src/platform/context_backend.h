// Internal to src/platform: the part every context backend shares, and what each backend file
// provides to context.cpp. The public API is context.h. The GLFW window (glfw_window.cpp) derives
// from BackendContext too.
#pragma once

#include <memory>
#include <string>

#include "platform/context.h"

namespace gd::detail {

// Several backends in one process share Mesa's single "current context" slot (libglapi), but each
// API only knows about its own contexts. So eglMakeCurrent after an OSMesa context took the thread
// can be a silent no-op (EGL thinks it is still current), and destroying an OSMesa context that
// OSMesa thinks current unbinds whatever is really current. BackendContext therefore tracks, per
// thread, which of our contexts is current, and releases it before another one is bound.
// (Measured on Mesa 22.3: without that, eglMakeCurrent returns EGL_TRUE and GL still reaches the
// OSMesa context.) glad's pointers are process-wide, so threads must not mix backends.
class BackendContext : public GlContext {
 public:
  // backend: "egl", "osmesa" (starts error messages); label: "EGL surfaceless" (starts
  // description).
  BackendContext(const char* backend, std::string label)
      : backend_(backend), label_(std::move(label)) {}

  // Releases this thread's other current context, binds this one and points glad at it.
  void make_current() final;
  // The same without touching glad, for the create functions, before GL is loaded: "" when bound,
  // else the reason.
  std::string try_bind_current();

  std::string description() const override;  // "LABEL: RENDERER, OpenGL VERSION"
  void set_gl_strings(std::string renderer, std::string version) {
    renderer_ = std::move(renderer);
    version_ = std::move(version);
  }

 protected:
  virtual std::string bind() = 0;      // the backend's make-current: "" or why it failed
  virtual void unbind() noexcept = 0;  // the backend's release-from-this-thread
  // Every derived destructor calls this before destroying its context.
  void release_if_current() noexcept;

 private:
  const char* backend_;
  std::string label_;
  std::string renderer_;
  std::string version_;
};

// Loads GL through glad for `context`, which is current, and checks it is at least 3.3. Throws
// ContextError("BACKEND: ...") with GL_VERSION and GL_RENDERER when it is older.
void load_gl(BackendContext& context, const char* backend);

// Each returns a context that is current on the calling thread (try_bind_current), with GL not yet
// loaded, or throws ContextError("egl: ..." / "osmesa: ..."). Defined only where built in.
std::unique_ptr<BackendContext> create_egl_context();
std::unique_ptr<BackendContext> create_osmesa_context();

}  // namespace gd::detail
