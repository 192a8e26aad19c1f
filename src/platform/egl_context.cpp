// EGL headless context: a hardware device through EGL_EXT_platform_device where a GPU driver offers
// one, else Mesa's surfaceless platform (llvmpipe on CI). No surface: drawing goes to an FBO.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "platform/context_backend.h"
#include "platform/enum_names.h"

namespace gd::detail {
namespace {

std::string egl_error_name(EGLint code) {
  static const EnumName names[] = {
      GD_ENUM_NAME(EGL_SUCCESS),           GD_ENUM_NAME(EGL_NOT_INITIALIZED),
      GD_ENUM_NAME(EGL_BAD_ACCESS),        GD_ENUM_NAME(EGL_BAD_ALLOC),
      GD_ENUM_NAME(EGL_BAD_ATTRIBUTE),     GD_ENUM_NAME(EGL_BAD_CONFIG),
      GD_ENUM_NAME(EGL_BAD_CONTEXT),       GD_ENUM_NAME(EGL_BAD_CURRENT_SURFACE),
      GD_ENUM_NAME(EGL_BAD_DISPLAY),       GD_ENUM_NAME(EGL_BAD_MATCH),
      GD_ENUM_NAME(EGL_BAD_NATIVE_PIXMAP), GD_ENUM_NAME(EGL_BAD_NATIVE_WINDOW),
      GD_ENUM_NAME(EGL_BAD_PARAMETER),     GD_ENUM_NAME(EGL_BAD_SURFACE),
      GD_ENUM_NAME(EGL_CONTEXT_LOST),
  };
  return enum_name(names, static_cast<unsigned>(code), "EGL error");
}

// "STEP failed: EGL_BAD_MATCH" with the error EGL recorded for the failed call.
std::string failed(const std::string& step) {
  return step + " failed: " + egl_error_name(eglGetError());
}

bool has_extension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    const bool starts = p == list || p[-1] == ' ';
    const bool ends = p[n] == '\0' || p[n] == ' ';
    if (starts && ends) return true;
  }
  return false;
}

template <typename Fn>
Fn egl_proc(const char* name) {
  return reinterpret_cast<Fn>(eglGetProcAddress(name));
}

// eglGetPlatformDisplay returns the same EGLDisplay for the same arguments, and eglTerminate ends
// every context on it; so two contexts on one display must not terminate it under each other.
// (EGL_KHR_display_reference would do this for us; Mesa 22 does not offer it.)
std::mutex display_mutex;
std::map<EGLDisplay, int> display_users;

void retain_display(EGLDisplay dpy) {
  std::lock_guard<std::mutex> lock(display_mutex);
  ++display_users[dpy];
}

void release_display(EGLDisplay dpy) {
  std::lock_guard<std::mutex> lock(display_mutex);
  auto it = display_users.find(dpy);
  if (it == display_users.end() || --it->second > 0) return;
  display_users.erase(it);
  eglTerminate(dpy);
}

GlProc egl_get_proc(const char* name) { return eglGetProcAddress(name); }

// Owns the context and one reference to its display.
class EglContext final : public BackendContext {
 public:
  EglContext(std::string label, EGLDisplay dpy, EGLContext ctx)
      : BackendContext("egl", std::move(label)), dpy_(dpy), ctx_(ctx) {}
  ~EglContext() override {
    release_if_current();
    eglDestroyContext(dpy_, ctx_);
    release_display(dpy_);
  }
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  GetProcAddress proc_address() const override { return &egl_get_proc; }

 protected:
  std::string bind() override {
    if (eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_) == EGL_TRUE) return "";
    return failed("eglMakeCurrent(no surface)");
  }
  void unbind() noexcept override {
    eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }

 private:
  EGLDisplay dpy_;
  EGLContext ctx_;
};

// Initialises `dpy` and makes a current 3.3 core context on it. On failure returns null and puts
// the failed step in `why`, and lets go of the display again.
std::unique_ptr<BackendContext> context_on(EGLDisplay dpy, const std::string& label,
                                           std::string& why) {
  EGLint major = 0, minor = 0;
  if (eglInitialize(dpy, &major, &minor) != EGL_TRUE) {
    why = failed("eglInitialize");
    return nullptr;
  }
  retain_display(dpy);
  auto give_up = [&](std::string reason) -> std::unique_ptr<BackendContext> {
    why = std::move(reason);
    release_display(dpy);
    return nullptr;
  };

  const char* exts = eglQueryString(dpy, EGL_EXTENSIONS);
  const bool egl15 = major > 1 || (major == 1 && minor >= 5);
  if (!egl15 && !has_extension(exts, "EGL_KHR_create_context")) {
    return give_up("EGL " + std::to_string(major) + "." + std::to_string(minor) +
                   " without EGL_KHR_create_context cannot ask for a 3.3 core context");
  }
  if (!has_extension(exts, "EGL_KHR_surfaceless_context")) {
    return give_up("display lacks EGL_KHR_surfaceless_context (needed to draw without a surface)");
  }
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) return give_up(failed("eglBindAPI(EGL_OPENGL_API)"));

  // EGL_KHR_create_context's names have the same values as EGL 1.5's.
  // clang-format off
  const EGLint context_attribs[] = {
      EGL_CONTEXT_MAJOR_VERSION, 3,
      EGL_CONTEXT_MINOR_VERSION, 3,
      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
      EGL_NONE};
  // clang-format on
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!has_extension(exts, "EGL_KHR_no_config_context")) {
    // Any config that renders desktop GL will do: we never make a surface with it, so surface type
    // 0 (the default would demand window support, which a headless display may not have).
    // clang-format off
    const EGLint config_attribs[] = {
        EGL_SURFACE_TYPE, 0,
        EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
        EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
        EGL_NONE};
    // clang-format on
    EGLint count = 0;
    if (eglChooseConfig(dpy, config_attribs, &config, 1, &count) != EGL_TRUE) {
      return give_up(failed("eglChooseConfig (no EGL_KHR_no_config_context)"));
    }
    if (count < 1) return give_up("eglChooseConfig found no RGBA8 OpenGL config");
  }
  EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, context_attribs);
  if (ctx == EGL_NO_CONTEXT) return give_up(failed("eglCreateContext(OpenGL 3.3 core)"));
  auto context = std::make_unique<EglContext>(label, dpy, ctx);  // now owns ctx and dpy's reference
  why = context->try_bind_current();
  if (!why.empty()) return nullptr;
  return context;
}

bool software_forced() {
  const char* v = std::getenv("LIBGL_ALWAYS_SOFTWARE");
  return v != nullptr && *v != '\0' && std::strcmp(v, "0") != 0 && std::strcmp(v, "false") != 0;
}

struct HardwareDevice {
  EGLDeviceEXT device;
  std::string name;
  bool nvidia;
};

// Hardware devices only: Mesa's software device is the same llvmpipe that the surfaceless platform
// gives, so it is left to that path. NVIDIA devices first.
std::vector<HardwareDevice> hardware_devices(const char* client_exts) {
  std::vector<HardwareDevice> out;
  if (!has_extension(client_exts, "EGL_EXT_platform_device")) return out;
  if (!has_extension(client_exts, "EGL_EXT_device_enumeration") &&
      !has_extension(client_exts, "EGL_EXT_device_base")) {
    return out;
  }
  auto query_devices = egl_proc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  auto query_string = egl_proc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  if (query_devices == nullptr || query_string == nullptr) return out;

  EGLint count = 0;
  if (query_devices(0, nullptr, &count) != EGL_TRUE || count <= 0) return out;
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  if (query_devices(count, devices.data(), &count) != EGL_TRUE) return out;
  devices.resize(static_cast<std::size_t>(count));

  for (EGLDeviceEXT device : devices) {
    const char* exts = query_string(device, EGL_EXTENSIONS);
    if (has_extension(exts, "EGL_MESA_device_software")) continue;
    const bool nvidia = has_extension(exts, "EGL_NV_device_cuda");
    if (!nvidia && !has_extension(exts, "EGL_EXT_device_drm")) continue;  // cannot tell: skip
    std::string name = nvidia ? "NVIDIA" : "DRM";
    if (has_extension(exts, "EGL_EXT_device_drm")) {
      if (const char* file = query_string(device, EGL_DRM_DEVICE_FILE_EXT)) name = file;
    }
    out.push_back({device, name, nvidia});
  }
  std::stable_partition(out.begin(), out.end(), [](const HardwareDevice& d) { return d.nvidia; });
  return out;
}

}  // namespace

std::unique_ptr<BackendContext> create_egl_context() {
  // Client extensions (EGL 1.5 / EGL_EXT_client_extensions); null if neither is there.
  const char* client_exts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (client_exts == nullptr) eglGetError();  // clear EGL_BAD_DISPLAY from an old libEGL
  if (!has_extension(client_exts, "EGL_EXT_platform_base")) {
    const std::string list = client_exts && *client_exts ? client_exts : "none";
    throw ContextError(
        "egl: no EGL_EXT_platform_base (no EGL driver installed?); client extensions: " + list);
  }
  auto get_platform_display = egl_proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (get_platform_display == nullptr) {
    throw ContextError("egl: eglGetProcAddress(\"eglGetPlatformDisplayEXT\") returned null");
  }

  std::string reasons;
  auto note = [&](const std::string& what, const std::string& why) {
    if (!reasons.empty()) reasons += "; ";
    reasons += what + ": " + why;
  };

  // LIBGL_ALWAYS_SOFTWARE asks Mesa for llvmpipe; honour it here too (golden images are
  // llvmpipe's).
  if (!software_forced()) {
    for (const HardwareDevice& d : hardware_devices(client_exts)) {
      const std::string label = "EGL device " + d.name;
      EGLDisplay dpy = get_platform_display(EGL_PLATFORM_DEVICE_EXT, d.device, nullptr);
      if (dpy == EGL_NO_DISPLAY) {
        note(label, failed("eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT)"));
        continue;
      }
      std::string why;
      if (auto ctx = context_on(dpy, label, why)) return ctx;
      note(label, why);
    }
  }

  const std::string label = "EGL surfaceless";
  if (!has_extension(client_exts, "EGL_MESA_platform_surfaceless")) {
    note(label, "libEGL lacks EGL_MESA_platform_surfaceless");
  } else {
    EGLDisplay dpy =
        get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (dpy == EGL_NO_DISPLAY) {
      note(label, failed("eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA)"));
    } else {
      std::string why;
      if (auto ctx = context_on(dpy, label, why)) return ctx;
      note(label, why);
    }
  }
  throw ContextError("egl: " + reasons);
}

}  // namespace gd::detail
