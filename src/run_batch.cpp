#include "run_batch.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>

#include "app/scenes/script.h"
#include "app/scenes/script_source.h"
#include "app/screen/frame_builder.h"
#include "app/screen/layout.h"
#include "app/session/batch_list.h"
#include "app/session/data_paths.h"
#include "asset/fit.h"
#include "asset/gltf_loader.h"
#include "platform/atomic_file.h"
#include "platform/context.h"
#include "platform/gl_check.h"
#include "platform/offscreen.h"
#include "platform/png_writer.h"
#include "render/renderer.h"

namespace gd {

namespace {

// --out-dir is made if missing; one that cannot be written fails the whole batch at once, before
// any context exists, instead of once per script.
void prepare_out_dir(const std::string& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw OutputError(dir + ": cannot make the --out-dir folder (" + ec.message() + ")");
  if (!std::filesystem::is_directory(dir, ec))
    throw OutputError(dir + ": --out-dir is not a folder");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw OutputError(dir + ": cannot write in the --out-dir folder (" + std::strerror(errno) +
                      ")");
}

std::string json_for(const Options& o, const DemoState& state, const FontFace& font,
                     const Overlay& overlay, int width, int height) {
  std::string state_text, layout_text;
  if (o.print_state) state_text = state_json(state);
  if (o.print_layout)
    layout_text = layout_json(
        screen_layout(build_frames(state, font, width, height, overlay), width, height));
  if (!o.print_layout) return state_text;
  if (!o.print_state) return layout_text;
  const auto trim = [](std::string s) {
    while (!s.empty() && s.back() == '\n') s.pop_back();
    return s;
  };
  return "{\"state\": " + trim(state_text) + ",\n\"layout\": " + trim(layout_text) + "}\n";
}

// Renderers by model path, made on first use: the shaders are compiled once per model (once in
// all for the usual batch of one model).
class Renderers {
 public:
  struct Entry {
    std::unique_ptr<Renderer> renderer;
    float reach;  // Overlay::model_reach
  };
  explicit Renderers(std::shared_ptr<const FontFace> font) : font_(std::move(font)) {}
  Entry& get(const std::string& path) {
    auto it = by_path_.find(path);
    if (it != by_path_.end()) return it->second;
    const Model model = load_model(path);
    Entry e{std::make_unique<Renderer>(model, font_), asset::reach(model)};
    return by_path_.emplace(path, std::move(e)).first->second;
  }

 private:
  std::shared_ptr<const FontFace> font_;
  std::map<std::string, Entry> by_path_;
};

}  // namespace

int run_batch(const Options& o) {
  // 1. The list, and where the images go, before any context.
  BatchDefaults defaults;
  defaults.out_dir = o.out_dir;
  defaults.width = o.width;
  defaults.height = o.height;
  const std::vector<BatchEntry> entries = read_batch_list(o.batch, defaults);
  prepare_out_dir(o.out_dir);
  const std::string default_model = model_path(o);

  // 2. One context, one framebuffer (resized per entry), renderers kept for the whole batch.
  const Backend backend = parse_backend(o.backend).value_or(Backend::Auto);
  const std::unique_ptr<GlContext> context = create_headless_context(backend);
  enable_gl_debug_from_environment();
  Offscreen target(entries.empty() ? 1 : entries.front().width,
                   entries.empty() ? 1 : entries.front().height);
  const std::shared_ptr<const FontFace> font = hud_font();
  Renderers renderers(font);
  const std::vector<std::string> titles = scene_titles();

  // 3. Each entry from scratch: a fresh state and overlay; only GL objects and text atlases
  // (pure functions of the font and size) are kept.
  int rendered = 0, failed = 0;
  for (const BatchEntry& e : entries) {
    if (!e.problem.empty()) {
      std::fprintf(stderr, "%s: %s\n", e.where.c_str(), e.problem.c_str());
      ++failed;
      continue;
    }
    try {
      DemoState state;
      // A script that cannot be read is its list line's problem; a bad line in a script names
      // the script's own file and line.
      ScriptSource src;
      try {
        src = read_script_source(e.script);
      } catch (const ScriptError& err) {
        if (e.where == e.script) throw;
        throw ScriptError(e.where + ": " + err.what());
      }
      const Script script = parse_script(src.text, src.name, state.mode);
      const Renderers::Entry& model = renderers.get(e.model.empty() ? default_model : e.model);
      Renderer& renderer = *model.renderer;
      target.resize(e.width, e.height);
      Overlay overlay;
      overlay.scenes = titles;
      overlay.model_reach = model.reach;
      const auto render_to = [&](const DemoState& s, const std::string& path) {
        target.bind();
        for (const FrameData& f : build_frames(s, *font, e.width, e.height, overlay))
          renderer.draw(f);
        gl_check("drawing the scene");
        write_png(path, e.width, e.height, target.read_rgba());
      };
      run_script(script, state, render_to, o.time_limit);
      render_to(state, e.out);
      if (o.print_state || o.print_layout)
        write_file_atomic(json_path_for(e.out),
                          json_for(o, state, *font, overlay, e.width, e.height));
      ++rendered;
    } catch (const std::exception& err) {
      std::fprintf(stderr, "%s\n", err.what());
      ++failed;
    }
  }
  std::printf("%d rendered, %d failed\n", rendered, failed);
  return failed == 0 ? 0 : 1;
}

}  // namespace gd
