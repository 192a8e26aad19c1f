// OSMesa headless context (Mesa < 25.1 only; built when GIMBAL_HAVE_OSMESA). OSMesa insists on a
// colour buffer of its own to be current; ours is 1x1 and unused, since drawing goes to an FBO.
//
// libOSMesa is opened with dlopen when this backend is asked for, not linked: linked, it brings
// LLVM into every start of the program, 20 ms of CPU for an empty program (perf stat, this
// 2-core machine), paid also by the EGL default and by runs that draw nothing (--print-state,
// --help). A machine without it (Mesa >= 25.1) still runs the EGL backend.
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <array>
#include <cstdint>
#include <string>

#include "platform/context_backend.h"

namespace gd::detail {
namespace {

// X(function): the OSMesa functions this file calls.
#define GD_OSMESA_FUNCTIONS(X) \
  X(OSMesaCreateContextAttribs) X(OSMesaDestroyContext) X(OSMesaMakeCurrent) X(OSMesaGetProcAddress)

struct OsmesaApi {
#define GD_OSMESA_MEMBER(fn) decltype(&::fn) fn = nullptr;
  GD_OSMESA_FUNCTIONS(GD_OSMESA_MEMBER)
#undef GD_OSMESA_MEMBER
  std::string why;  // empty: every function is there
};

// Opened once, never closed (as a linked library would be). GIMBAL_OSMESA_SONAME is the soname of
// the library CMake found (libOSMesa.so.8 on Debian 12).
const OsmesaApi& osmesa() {
  static const OsmesaApi api = [] {
    OsmesaApi a;
    void* lib = ::dlopen(GIMBAL_OSMESA_SONAME, RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
      a.why = ::dlerror();
      return a;
    }
#define GD_OSMESA_LOAD(fn)                                     \
  a.fn = reinterpret_cast<decltype(&::fn)>(::dlsym(lib, #fn)); \
  if (!a.fn && a.why.empty()) a.why = GIMBAL_OSMESA_SONAME " has no " #fn;
    GD_OSMESA_FUNCTIONS(GD_OSMESA_LOAD)
#undef GD_OSMESA_LOAD
    return a;
  }();
  return api;
}

GlProc osmesa_get_proc(const char* name) {
  return reinterpret_cast<GlProc>(osmesa().OSMesaGetProcAddress(name));
}

class OsmesaContext final : public BackendContext {
 public:
  explicit OsmesaContext(OSMesaContext ctx) : BackendContext("osmesa", "OSMesa"), ctx_(ctx) {}
  ~OsmesaContext() override {
    release_if_current();
    osmesa().OSMesaDestroyContext(ctx_);
  }
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  GetProcAddress proc_address() const override { return &osmesa_get_proc; }

 protected:
  std::string bind() override {
    if (osmesa().OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1) == GL_TRUE)
      return "";
    return "OSMesaMakeCurrent(1x1 RGBA buffer) failed";
  }
  // (Not OSMesaGetCurrentContext() == ctx_: with EGL in the same process it can be wrong.)
  void unbind() noexcept override { osmesa().OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }

 private:
  OSMesaContext ctx_;
  std::array<std::uint8_t, 4> buffer_{};  // the 1x1 RGBA colour buffer OSMesa insists on
};

}  // namespace

std::unique_ptr<BackendContext> create_osmesa_context() {
  // clang-format off
  const int attribs[] = {
      OSMESA_FORMAT, OSMESA_RGBA,
      OSMESA_DEPTH_BITS, 24,
      OSMESA_PROFILE, OSMESA_CORE_PROFILE,
      OSMESA_CONTEXT_MAJOR_VERSION, 3,
      OSMESA_CONTEXT_MINOR_VERSION, 3,
      0};
  // clang-format on
  const OsmesaApi& api = osmesa();
  if (!api.why.empty()) throw ContextError("osmesa: cannot load OSMesa (" + api.why + ")");
  OSMesaContext ctx = api.OSMesaCreateContextAttribs(attribs, nullptr);
  // OSMesa reports no reason; in practice a null context means the version/profile was refused.
  if (ctx == nullptr) {
    throw ContextError(
        "osmesa: OSMesaCreateContextAttribs(RGBA, depth 24, OpenGL 3.3 core) failed");
  }
  auto context = std::make_unique<OsmesaContext>(ctx);
  const std::string why = context->try_bind_current();
  if (!why.empty()) throw ContextError("osmesa: " + why);
  return context;
}

}  // namespace gd::detail
