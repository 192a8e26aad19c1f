// The baseline of the batch benchmark as issue 21 defines it: for each script of a batch list,
// the steady frame of that script's final state (build_frames + draw + readback, on a warm
// context, as the batch draws it: the same overlay, model and size) plus the PNG encode of that
// image. Prints one line per script and the mean per image, which run_benchmarks.sh sets beside
// the batch's own time per image.
//
//   batch_baseline [--backend egl|osmesa] [--frames N] LIST
//
// Exit: 0, 1 on any error, 77 when the backend makes no context here.
// Each script's frame is drawn `warmup` times (llvmpipe compiles what it has not seen), then
// timed over `frames` frames (the median); its PNG is written `frames` times to a temporary file
// (the median).
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

#include "app/scenes/script.h"
#include "app/scenes/script_source.h"
#include "app/screen/frame_builder.h"
#include "app/session/batch_list.h"
#include "app/session/data_paths.h"
#include "asset/fit.h"
#include "asset/gltf_loader.h"
#include "bench_util.h"
#include "platform/context.h"
#include "platform/gl_check.h"
#include "platform/offscreen.h"
#include "platform/png_writer.h"
#include "render/renderer.h"

namespace {

using gd::bench::median;
using gd::bench::now_ms;

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr,
               "batch_baseline: %s\nusage: batch_baseline [--backend egl|osmesa] [--frames N] "
               "LIST\n",
               why.c_str());
  std::exit(2);
}

struct Args {
  gd::Backend backend = gd::Backend::Egl;
  int frames = 5;
  int warmup = 2;
  std::string list;
};

Args parse_args(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string f = argv[i];
    if (f == "--backend" && i + 1 < argc) {
      const std::string b = argv[++i];
      if (b == "egl") a.backend = gd::Backend::Egl;
      else if (b == "osmesa") a.backend = gd::Backend::Osmesa;
      else usage("--backend takes egl or osmesa");
    } else if (f == "--frames" && i + 1 < argc) {
      a.frames = std::atoi(argv[++i]);
      if (a.frames < 1) usage("--frames needs a positive number");
    } else if (!f.empty() && f[0] != '-' && a.list.empty()) {
      a.list = f;
    } else {
      usage("unknown argument '" + f + "'");
    }
  }
  if (a.list.empty()) usage("no LIST");
  return a;
}

struct Drawer {
  std::unique_ptr<gd::Renderer> renderer;
  float reach;
};

}  // namespace

int main(int argc, char** argv) {
  // The bundled data (the aircraft, the scene titles of the help's list), as the batch finds it
  // (data_paths.h); this program does not sit beside gimbal-demo, where it is found by default.
  setenv("GIMBAL_ASSET_DIR", GIMBAL_ASSET_DIR, 0);
  std::string png;
  try {
    const Args args = parse_args(argc, argv);
    const std::vector<gd::BatchEntry> entries = gd::read_batch_list(args.list, {});
    const std::unique_ptr<gd::GlContext> ctx = gd::create_headless_context(args.backend);
    const std::shared_ptr<const gd::FontFace> font = gd::hud_font();
    const std::vector<std::string> titles = gd::scene_titles();
    std::map<std::string, Drawer> drawers;
    png = (std::getenv("TMPDIR") ? std::string(std::getenv("TMPDIR")) : std::string("/tmp")) +
          "/batch_baseline-" + std::to_string(::getpid()) + ".png";
    std::vector<double> per_image;
    for (const gd::BatchEntry& e : entries) {
      if (!e.problem.empty()) throw std::runtime_error(e.where + ": " + e.problem);
      const std::string model_file = e.model.empty() ? gd::model_path(gd::Options{}) : e.model;
      auto it = drawers.find(model_file);
      if (it == drawers.end()) {
        const gd::Model model = gd::load_model(model_file);
        it = drawers
                 .emplace(model_file, Drawer{std::make_unique<gd::Renderer>(model, font),
                                             gd::asset::reach(model)})
                 .first;
      }
      gd::DemoState state;
      const gd::ScriptSource src = gd::read_script_source(e.script);
      gd::run_script(gd::parse_script(src.text, src.name, state.mode), state, nullptr);
      gd::Overlay overlay;
      overlay.scenes = titles;
      overlay.model_reach = it->second.reach;
      gd::Offscreen target(e.width, e.height);
      const auto frame = [&] {
        target.bind();
        for (const gd::FrameData& f : gd::build_frames(state, *font, e.width, e.height, overlay))
          it->second.renderer->draw(f);
        std::vector<std::uint8_t> rgba = target.read_rgba();
        gd::gl_check("a frame");
        return rgba;
      };
      std::vector<std::uint8_t> rgba;
      for (int i = 0; i < args.warmup; ++i) rgba = frame();
      std::vector<double> frame_ms, png_ms;
      for (int i = 0; i < args.frames; ++i) {
        const double t0 = now_ms();
        rgba = frame();
        frame_ms.push_back(now_ms() - t0);
      }
      for (int i = 0; i < args.frames; ++i) {
        // write_png filters its buffer in place, in the spare room read_rgba leaves.
        std::vector<std::uint8_t> copy;
        copy.reserve(rgba.capacity());
        copy.assign(rgba.begin(), rgba.end());
        const double t0 = now_ms();
        gd::write_png(png, e.width, e.height, std::move(copy));
        png_ms.push_back(now_ms() - t0);
      }
      const double f = median(frame_ms), p = median(png_ms);
      per_image.push_back(f + p);
      std::printf("@baseline %s %.3f %.3f\n", e.script.c_str(), f, p);
    }
    std::remove(png.c_str());
    double sum = 0.0;
    for (double v : per_image) sum += v;
    std::printf("@baseline_mean %zu %.3f\n", per_image.size(),
                per_image.empty() ? 0.0 : sum / static_cast<double>(per_image.size()));
    return 0;
  } catch (const gd::ContextError& e) {
    std::printf("SKIPPED: %s\n", e.what());
    return 77;
  } catch (const std::exception& e) {
    if (!png.empty()) std::remove(png.c_str());
    std::fprintf(stderr, "batch_baseline: %s\n", e.what());
    return 1;
  }
}
