#include "run_headless.h"

#include <cstdlib>
#include <stdexcept>

#include "app/scenes/script.h"
#include "app/screen/frame_builder.h"
#include "app/session/data_paths.h"
#include "asset/fit.h"
#include "asset/gltf_loader.h"
#include "platform/context.h"
#include "platform/gl_check.h"
#include "platform/offscreen.h"
#include "platform/png_writer.h"
#include "record/record_scene.h"
#include "render/renderer.h"

namespace gd {

int run_headless(const Options& o) {
  // 1. Everything that can be wrong with the input is found before any context or file exists.
  Offscreen::validate_size(o.width, o.height);
  Model model = load_model(model_path(o));
  DemoState state;
  Script script;
  if (!o.script.empty()) script = load_script(o.script, state.mode);
  if (!o.record.empty()) check_recording(record_request(o));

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
  overlay.model_reach = asset::reach(model);
  model = Model();  // uploaded: the CPU copy of a large model need not stay for the frames
  overlay.scenes = scene_titles();  // the help overlay lists them as the viewer does

  const auto draw = [&](const DemoState& s) {
    target.bind();
    for (const FrameData& f : build_frames(s, *font, o.width, o.height, overlay)) renderer.draw(f);
    gl_check("drawing the scene");
    return target.read_rgba();
  };
  const auto render_to = [&](const DemoState& s, const std::string& path) {
    write_png(path, o.width, o.height, draw(s));
  };

  // 3a. --record: the script in scene time, every frame to the video (record/record_scene.h).
  if (!o.record.empty()) {
    record_scene(record_request(o), script, state, draw, render_to);
    return 0;
  }

  // 3b. The script, with its screenshots, then the final state to --out.
  run_script(script, state, render_to);
  render_to(state, o.out);
  return 0;
}

}  // namespace gd
