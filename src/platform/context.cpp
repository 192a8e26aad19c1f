// Choosing a headless backend, and loading GL through glad once a context is current.
#include <glad/gl.h>

#include <string>

#include "platform/context.h"
#include "platform/context_backend.h"

namespace gd {

const char* backend_name(Backend backend) {
  switch (backend) {
    case Backend::Auto: return "auto";
    case Backend::Egl: return "egl";
    case Backend::Osmesa: return "osmesa";
  }
  return "?";
}

std::optional<Backend> parse_backend(std::string_view name) {
  for (Backend b : {Backend::Auto, Backend::Egl, Backend::Osmesa}) {
    if (name == backend_name(b)) return b;
  }
  return std::nullopt;
}

namespace detail {
namespace {

// Our context that is current on this thread, as far as we know (see context_backend.h).
thread_local BackendContext* current_context = nullptr;

// The loader glad's pointers were last filled from. glad keeps them in process-wide globals; EGL
// (through libglvnd) and OSMesa hand out different entry points, and pointers loaded for one do not
// reach a context of the other.
GetProcAddress loaded_for = nullptr;

int load_glad(GetProcAddress proc) {
  loaded_for = nullptr;
  const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(proc));
  if (version != 0) loaded_for = proc;
  return version;
}

std::string gl_string(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "(null)";
}

std::unique_ptr<BackendContext> create(Backend backend) {
  std::unique_ptr<BackendContext> context;
  if (backend == Backend::Egl) {
#if GIMBAL_HAVE_EGL
    context = create_egl_context();
#else
    throw ContextError(
        "egl: this build has no EGL backend (configured without GIMBAL_WITH_EGL or libegl-dev)");
#endif
  } else {
#if GIMBAL_HAVE_OSMESA
    context = create_osmesa_context();
#else
    throw ContextError(
        "osmesa: this build has no OSMesa backend (Mesa >= 25.1 removed it); use --backend egl");
#endif
  }
  load_gl(*context, backend_name(backend));
  return context;
}

}  // namespace

void load_gl(BackendContext& context, const char* backend) {
  const int version = load_glad(context.proc_address());
  if (version == 0) {
    throw ContextError(std::string(backend) +
                       ": gladLoadGL failed (no GL_VERSION from the current context)");
  }
  const std::string renderer = gl_string(GL_RENDERER);
  const std::string gl_version = gl_string(GL_VERSION);
  if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33) {
    throw ContextError(std::string(backend) + ": need OpenGL 3.3, got GL_VERSION \"" + gl_version +
                       "\" from GL_RENDERER \"" + renderer + "\"");
  }
  context.set_gl_strings(renderer, gl_version);
}

std::string BackendContext::description() const {
  return label_ + ": " + renderer_ + ", OpenGL " + version_;
}

std::string BackendContext::try_bind_current() {
  if (current_context != nullptr && current_context != this) current_context->unbind();
  current_context = nullptr;
  std::string why = bind();
  if (why.empty()) current_context = this;
  return why;
}

void BackendContext::make_current() {
  const std::string why = try_bind_current();
  if (!why.empty()) throw ContextError(std::string(backend_) + ": " + why);
  if (loaded_for != proc_address() && load_glad(proc_address()) == 0) {
    throw ContextError(std::string(backend_) + ": gladLoadGL failed after make_current");
  }
}

void BackendContext::release_if_current() noexcept {
  if (current_context != this) return;
  unbind();
  current_context = nullptr;
}

}  // namespace detail

std::unique_ptr<GlContext> create_headless_context(Backend backend) {
  if (backend != Backend::Auto) return detail::create(backend);
  try {
    return detail::create(Backend::Egl);
  } catch (const ContextError& egl) {
    try {
      return detail::create(Backend::Osmesa);
    } catch (const ContextError& osmesa) {
      throw ContextError(std::string("auto: no headless context (") + egl.what() + "; " +
                         osmesa.what() + ")");
    }
  }
}

}  // namespace gd
