#include "run_headless.h"

#include "app/frame_builder.h"
#include "app/lecture_scenes.h"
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
  return asset_dir(GIMBAL_ASSET_DIR) + "/aircraft.glb";
}

std::string scenes_path() { return asset_dir(GIMBAL_ASSET_DIR) + "/scenes"; }

std::vector<std::string> scene_titles() {
  std::vector<std::string> titles;
  for (const SceneFile& f : list_scenes(scenes_path())) titles.push_back(f.title);
  return titles;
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
  // GIMBAL_GL_DEBUG=1: KHR_debug reports every GL error inside the call that made it, and the run
  // stops there with the driver's message (non-zero exit) instead of at the next gl_check.
  enable_gl_debug_from_environment();
  Offscreen target(o.width, o.height);
  const std::shared_ptr<const FontFace> font = hud_font();
  Renderer renderer(model, font);
  Overlay overlay;
  overlay.scenes = scene_titles();  // the help overlay lists them as the viewer does

  const auto render_to = [&](const DemoState& s, const std::string& path) {
    target.bind();
    for (const FrameData& f : build_frames(s, *font, o.width, o.height, overlay))
      renderer.draw(f);
    gl_check("drawing the scene");
    write_png(path, o.width, o.height, target.read_rgba());
  };

  // 3. The script, with its screenshots, then the final state to --out.
  run_script(script, state, render_to);
  render_to(state, o.out);
  return 0;
}

}  // namespace gd
