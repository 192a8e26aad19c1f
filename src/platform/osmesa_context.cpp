// OSMesa headless context (Mesa < 25.1 only; built when GIMBAL_HAVE_OSMESA). OSMesa insists on a
// colour buffer of its own to be current; ours is 1x1 and unused, since drawing goes to an FBO.
#include <GL/osmesa.h>

#include <array>
#include <cstdint>
#include <string>

#include "platform/context_backend.h"

namespace gd::detail {
namespace {

GlProc osmesa_get_proc(const char* name) {
  return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name));
}

class OsmesaContext final : public BackendContext {
 public:
  explicit OsmesaContext(OSMesaContext ctx) : BackendContext("osmesa", "OSMesa"), ctx_(ctx) {}
  ~OsmesaContext() override {
    release_if_current();
    OSMesaDestroyContext(ctx_);
  }
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  GetProcAddress proc_address() const override { return &osmesa_get_proc; }

 protected:
  std::string bind() override {
    if (OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1) == GL_TRUE) return "";
    return "OSMesaMakeCurrent(1x1 RGBA buffer) failed";
  }
  // (Not OSMesaGetCurrentContext() == ctx_: with EGL in the same process it can be wrong.)
  void unbind() noexcept override { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }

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
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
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
