#include "headless.h"

#include <cstdlib>

#include "app/scene_builder.h"
#include "app/script.h"
#include "asset/gltf_loader.h"
#include "platform/context.h"
#include "platform/gl_check.h"
#include "platform/offscreen.h"
#include "platform/png_writer.h"
#include "render/renderer.h"

namespace gd {

std::string model_path(const Options& o) {
  if (!o.model.empty()) return o.model;
  // GIMBAL_ASSET_DIR in the environment lets an installed or moved binary find its assets.
  const char* dir = std::getenv("GIMBAL_ASSET_DIR");
  return std::string(dir && *dir ? dir : GIMBAL_ASSET_DIR) + "/aircraft.glb";
}

int run_headless(const Options& o) {
  // 1. Everything that can be wrong with the input is found before any context or file exists.
  Offscreen::validate_size(o.width, o.height);
  const Model model = load_model(model_path(o));
  DemoState state;
  Script script;
  if (!o.script.empty()) script = load_script(o.script, state.mode);

  // 2. Context, framebuffer, renderer.
  const Backend backend = parse_backend(o.backend).value_or(Backend::Auto);
  const std::unique_ptr<GlContext> context = create_headless_context(backend);
  Offscreen target(o.width, o.height);
  Renderer renderer(model, GIMBAL_FONT);

  const auto render_to = [&](const DemoState& s, const std::string& path) {
    target.bind();
    renderer.draw(build_frame(s, o.width, o.height));
    gl_check("drawing the scene");
    write_png(path, o.width, o.height, target.read_rgba());
  };

  // 3. The script, with its screenshots, then the final state to --out.
  run_script(script, state, render_to);
  render_to(state, o.out);
  return 0;
}

}  // namespace gd
