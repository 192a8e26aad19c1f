// Steady-state frame time of the full scene against the floor, per headless backend and size.
//
//   frame_bench [--backend egl|osmesa|all] [--sizes 1280x720,1920x1080] [--reps 7] [--frames 8]
//               [--warmup 4] [--smoke] [--breakdown]
//
// A frame is what a redraw costs end to end: build_frame (DemoState -> FrameData), Renderer::draw,
// a full-size glReadPixels (Offscreen::read_rgba, which waits for the rasteriser: it is the
// glFinish), and gd::gl_check. The floor is measured in the same process, on the same context and
// framebuffer: a bare clear plus the same readback and gl_check. Floor and scene blocks alternate,
// `reps` times, each block `frames` frames long; each figure is the median of the block means.
// Wall time is the figure; process CPU time (all threads, llvmpipe's included) is printed beside
// it because it moves less when other work shares the machine.
//
// Before timing, each scene's image is checked to differ from the clear colour (it drew something)
// and the floor's to be the clear colour exactly: a benchmark of a broken frame is worthless.
//
// It also prints where a one-shot render's time goes inside the process (context, model, renderer,
// first frame, PNG) at 1280x720, on a fresh context per backend.
//
// --breakdown also times each scene, at the first size, with parts of its FrameData left out (HUD,
// labels, lines, translucent items, all items), to show where a frame's time goes; the differences
// are estimates (llvmpipe bins and shades in tiles, so the parts' costs do not add up exactly).
//
// Lines starting with '@' are for tests/bench/run_benchmarks.sh; the rest is for people.
// Exit: 0, 1 on any error (GL errors included), 77 when no backend could make a context.
#include <glad/gl.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include "app/scenes/script.h"
#include "app/screen/frame_builder.h"
#include "app/state/state.h"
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
using gd::bench::Size;

struct Args {
  std::vector<gd::Backend> backends{gd::Backend::Egl, gd::Backend::Osmesa};
  std::vector<Size> sizes{{1280, 720}, {1920, 1080}};
  int reps = 7;
  int frames = 8;
  int warmup = 4;
  bool smoke = false;
  bool breakdown = false;
};

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr,
               "frame_bench: %s\nusage: frame_bench [--backend egl|osmesa|all] "
               "[--sizes WxH,...] [--reps N] [--frames N] [--warmup N] [--smoke] [--breakdown]\n",
               why.c_str());
  std::exit(2);
}

int positive(const std::string& flag, const char* value) {
  const int v = std::atoi(value);
  if (v < 1) usage(flag + " needs a positive number");
  return v;
}

Args parse_args(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string f = argv[i];
    const auto value = [&]() -> const char* {
      if (i + 1 >= argc) usage(f + " needs a value");
      return argv[++i];
    };
    if (f == "--backend") {
      const std::string b = value();
      if (b == "all") {
        a.backends = {gd::Backend::Egl, gd::Backend::Osmesa};
      } else if (auto parsed = gd::parse_backend(b); parsed && *parsed != gd::Backend::Auto) {
        a.backends = {*parsed};
      } else {
        usage("unknown backend '" + b + "'");
      }
    } else if (f == "--sizes") {
      a.sizes.clear();
      for (const std::string& s : gd::bench::split(value(), ',')) {
        const auto size = gd::bench::parse_size(s);
        if (!size) usage("bad size '" + s + "'");
        a.sizes.push_back(*size);
      }
      if (a.sizes.empty()) usage("--sizes is empty");
    } else if (f == "--reps") {
      a.reps = positive(f, value());
    } else if (f == "--frames") {
      a.frames = positive(f, value());
    } else if (f == "--warmup") {
      a.warmup = std::atoi(value());
    } else if (f == "--smoke") {
      a.smoke = true;
    } else if (f == "--breakdown") {
      a.breakdown = true;
    } else {
      usage("unknown argument '" + f + "'");
    }
  }
  if (a.smoke) {  // one frame of each kind: checks the binary runs, measures nothing
    a.sizes = {{320, 180}};
    a.reps = a.frames = 1;
    a.warmup = 0;
  }
  return a;
}

std::string asset_path() {
  const char* dir = std::getenv("GIMBAL_ASSET_DIR");
  return std::string(dir && *dir ? dir : GIMBAL_ASSET_DIR) + "/aircraft.glb";
}

struct Scene {
  const char* name;
  gd::DemoState state;
};

std::vector<Scene> make_scenes() {
  std::vector<Scene> scenes;
  scenes.push_back({"default", gd::DemoState{}});
  // The lock scene of tests/golden/scenes/lock_yxz.txt: halos, the lost direction, more HUD.
  Scene lock{"lock", gd::DemoState{}};
  const gd::Script script = gd::parse_script("euler 30 90 0\n", "lock", lock.state.mode);
  gd::run_script(script, lock.state, nullptr);
  scenes.push_back(std::move(lock));
  return scenes;
}

const gd::FrameData kDefaultFrame;  // its clear colour is the scene's

// One floor frame: a bare clear of the whole framebuffer, then the same readback.
std::vector<std::uint8_t> floor_frame(const gd::Offscreen& target) {
  target.bind();
  glClearColor(kDefaultFrame.clear.r, kDefaultFrame.clear.g, kDefaultFrame.clear.b,
               kDefaultFrame.clear.a);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  std::vector<std::uint8_t> pixels = target.read_rgba();
  gd::gl_check("a floor frame (clear + readback)");
  return pixels;
}

// One scene frame: DemoState -> FrameData -> draw -> readback.
std::vector<std::uint8_t> scene_frame(gd::Renderer& renderer, const gd::Offscreen& target,
                                      const gd::DemoState& state) {
  target.bind();
  renderer.draw(gd::build_frame(state, *gd::hud_font(), target.width(), target.height()));
  std::vector<std::uint8_t> pixels = target.read_rgba();
  gd::gl_check("a scene frame (draw + readback)");
  return pixels;
}

// Share of pixels that are not the clear colour (within 1 level: the clear is converted once).
double drawn_share(const std::vector<std::uint8_t>& rgba) {
  auto level = [](float c) { return static_cast<int>(c * 255.0f + 0.5f); };
  const int r = level(kDefaultFrame.clear.r), g = level(kDefaultFrame.clear.g),
            b = level(kDefaultFrame.clear.b);
  std::size_t differ = 0;
  for (std::size_t i = 0; i + 3 < rgba.size(); i += 4) {
    if (std::abs(rgba[i] - r) > 1 || std::abs(rgba[i + 1] - g) > 1 || std::abs(rgba[i + 2] - b) > 1)
      ++differ;
  }
  return static_cast<double>(differ) / static_cast<double>(rgba.size() / 4);
}

struct Timing {
  double wall_ms = 0, cpu_ms = 0;  // per frame
};

// Mean wall and process CPU time per frame over one block.
template <typename F>
Timing block(int frames, F&& frame) {
  const double t0 = now_ms(), c0 = gd::bench::process_cpu_ms();
  for (int i = 0; i < frames; ++i) frame();
  return {(now_ms() - t0) / frames, (gd::bench::process_cpu_ms() - c0) / frames};
}

struct Medians {
  std::vector<Timing> blocks;
  double wall() const {
    std::vector<double> v;
    for (const Timing& t : blocks) v.push_back(t.wall_ms);
    return median(v);
  }
  double cpu() const {
    std::vector<double> v;
    for (const Timing& t : blocks) v.push_back(t.cpu_ms);
    return median(v);
  }
};

std::string temp_png(const char* what) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/frame_bench-" + std::to_string(::getpid()) +
         "-" + what + ".png";
}

// Where a one-shot render's time goes inside the process, phase by phase, on a fresh context.
void oneshot_phases(gd::Backend backend, const Args& args) {
  const Size size = args.smoke ? args.sizes[0] : Size{1280, 720};
  struct Mark {
    const char* name;
    double wall, cpu;
  };
  std::vector<Mark> marks{{"start", now_ms(), gd::bench::process_cpu_ms()}};
  const auto mark = [&](const char* name) {
    marks.push_back({name, now_ms(), gd::bench::process_cpu_ms()});
  };
  const std::unique_ptr<gd::GlContext> ctx = gd::create_headless_context(backend);
  mark("context");
  const gd::Model model = gd::load_model(asset_path());
  mark("model");
  gd::Offscreen target(size.width, size.height);
  gd::Renderer renderer(model, gd::hud_font());
  gd::gl_check("creating the renderer");
  mark("renderer");
  const gd::DemoState state;
  std::vector<std::uint8_t> px = scene_frame(renderer, target, state);
  mark("first_frame");
  px = scene_frame(renderer, target, state);
  mark("warm_frame");
  const std::string path = temp_png("phase");
  gd::write_png(path, size.width, size.height, std::move(px));  // as gimbal-demo does
  mark("png");
  std::remove(path.c_str());
  static const char* const what[] = {"",
                                     "context + glad",
                                     "load aircraft.glb",
                                     "offscreen + renderer (shaders, font)",
                                     "first frame (draw + readback)",
                                     "second frame (warm)",
                                     "write_png (default level)"};
  const char* b = gd::backend_name(backend);
  std::printf(
      "\nIn-process phases of a one-shot render, %s %s (cold: the first frame pays "
      "llvmpipe's shader variants); wall, CPU\n",
      b, size.text().c_str());
  std::string line = std::string("@phase ") + b + " " + size.text();
  for (std::size_t k = 1; k < marks.size(); ++k) {
    const double w = marks[k].wall - marks[k - 1].wall, c = marks[k].cpu - marks[k - 1].cpu;
    std::printf("  %-38s %9.2f ms %9.2f ms\n", what[k], w, c);
    char buf[96];
    std::snprintf(buf, sizeof buf, " %s=%.1f/%.1f", marks[k].name, w, c);
    line += buf;
  }
  std::printf("%s\n", line.c_str());
}

// The scene frame with parts of the FrameData left out; each variant timed like the scene.
void breakdown(gd::Renderer& renderer, const gd::Offscreen& target, const Scene& scene,
               const Args& args, const char* bname) {
  const gd::FrameData full =
      gd::build_frame(scene.state, *gd::hud_font(), target.width(), target.height());
  struct Variant {
    const char* name;
    gd::FrameData frame;
  };
  std::vector<Variant> v;
  v.push_back({"full", full});
  v.push_back({"no_hud", full});
  v.back().frame.hud.clear();
  v.push_back({"no_hud_labels", v.back().frame});
  v.back().frame.labels.clear();
  v.push_back({"no_hud_labels_lines", v.back().frame});
  v.back().frame.lines.clear();
  v.push_back({"opaque_items_only", v.back().frame});
  auto& items = v.back().frame.items;
  items.erase(std::remove_if(items.begin(), items.end(),
                             [](const gd::DrawItem& i) { return i.color.a < 1.0f; }),
              items.end());
  v.push_back({"renderer_clear_only", v.back().frame});
  v.back().frame.items.clear();
  v.push_back({"hud_only", full});
  v.back().frame.items.clear();
  v.back().frame.lines.clear();
  v.back().frame.labels.clear();
  const auto frame = [&](const gd::FrameData& f) {
    target.bind();
    renderer.draw(f);
    target.read_rgba();
    gd::gl_check("a breakdown frame");
  };
  for (int i = 0; i < args.warmup + 1; ++i)
    for (const Variant& x : v) frame(x.frame);
  std::vector<Medians> t(v.size());
  for (int r = 0; r < args.reps; ++r)
    for (std::size_t k = 0; k < v.size(); ++k)
      t[k].blocks.push_back(block(args.frames, [&] { frame(v[k].frame); }));
  std::printf("    breakdown %s %dx%d %s (draw + readback, FrameData prebuilt; wall, CPU):\n",
              bname, target.width(), target.height(), scene.name);
  for (std::size_t k = 0; k < v.size(); ++k) {
    std::printf("      %-22s %8.2f ms %8.2f ms\n", v[k].name, t[k].wall(), t[k].cpu());
    std::printf("@breakdown %s %dx%d %s %s %.3f %.3f\n", bname, target.width(), target.height(),
                scene.name, v[k].name, t[k].wall(), t[k].cpu());
  }
}

// Returns false when the backend cannot make a context here (reported, not an error).
bool bench_backend(gd::Backend backend, const Args& args, const gd::Model& model,
                   const std::vector<Scene>& scenes) {
  const char* bname = gd::backend_name(backend);
  try {
    oneshot_phases(backend, args);
  } catch (const gd::ContextError& e) {
    std::printf("SKIPPED %s: %s\n", bname, e.what());
    return false;
  }
  std::unique_ptr<gd::GlContext> ctx;
  try {
    ctx = gd::create_headless_context(backend);
  } catch (const gd::ContextError& e) {
    std::printf("SKIPPED %s: %s\n", bname, e.what());
    return false;
  }
  const std::string desc = ctx->description();
  std::printf("\n%s: %s\n", bname, desc.c_str());
  std::printf("@gl %s %s\n", bname, desc.c_str());
  gd::gl_check("creating the context");

  gd::Renderer renderer(model, gd::hud_font());
  gd::gl_check("creating the renderer");
  std::printf("  %-10s %-8s %12s %12s %8s %8s %12s %12s %8s\n", "size", "scene", "frame ms",
              "floor ms", "ratio", "drawn", "frame CPU", "floor CPU", "ratio");
  for (const Size& size : args.sizes) {
    gd::Offscreen target(size.width, size.height);
    // Warm-up, and the checks that the frames are what they claim to be.
    const std::vector<std::uint8_t> floor_px = floor_frame(target);
    if (drawn_share(floor_px) != 0.0)
      throw std::runtime_error("the floor frame is not the clear colour");
    std::vector<double> shares;
    for (const Scene& s : scenes) {
      const double share = drawn_share(scene_frame(renderer, target, s.state));
      if (share < 0.01) {
        throw std::runtime_error(std::string("scene '") + s.name + "' drew almost nothing (" +
                                 std::to_string(share * 100) + "% of the pixels)");
      }
      shares.push_back(share);
    }
    for (int i = 0; i < args.warmup; ++i) {
      floor_frame(target);
      for (const Scene& s : scenes) scene_frame(renderer, target, s.state);
    }
    // Alternating blocks: a slow patch (another engineer's build) hits floor and scene alike.
    Medians floor_t;
    std::vector<Medians> scene_t(scenes.size());
    for (int r = 0; r < args.reps; ++r) {
      floor_t.blocks.push_back(block(args.frames, [&] { floor_frame(target); }));
      for (std::size_t k = 0; k < scenes.size(); ++k)
        scene_t[k].blocks.push_back(
            block(args.frames, [&] { scene_frame(renderer, target, scenes[k].state); }));
    }
    const double floor_med = floor_t.wall(), floor_cpu = floor_t.cpu();
    for (std::size_t k = 0; k < scenes.size(); ++k) {
      const double med = scene_t[k].wall(), cpu = scene_t[k].cpu();
      std::printf("  %-10s %-8s %12.2f %12.2f %8.2f %7.1f%% %12.2f %12.2f %8.2f\n",
                  size.text().c_str(), scenes[k].name, med, floor_med, med / floor_med,
                  shares[k] * 100, cpu, floor_cpu, cpu / floor_cpu);
      std::printf("@frame %s %s %s %.3f %.3f %.3f %.3f\n", bname, size.text().c_str(),
                  scenes[k].name, med, floor_med, cpu, floor_cpu);
    }
    if (args.breakdown && &size == &args.sizes.front())
      for (const Scene& s : scenes) breakdown(renderer, target, s, args, bname);
    std::fflush(stdout);
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse_args(argc, argv);
  try {
    const gd::Model model = gd::load_model(asset_path());
    const std::vector<Scene> scenes = make_scenes();
    std::printf(
        "frame_bench: %d rep(s) x %d frame(s) per block, %d warm-up frame(s); frame = "
        "build_frame + draw + glReadPixels + gl_check; floor = clear + glReadPixels + "
        "gl_check\n",
        args.reps, args.frames, args.warmup);
    int ran = 0;
    for (gd::Backend b : args.backends) ran += bench_backend(b, args, model, scenes);
    if (ran == 0) {
      std::printf("SKIPPED: no headless backend could make a context\n");
      return 77;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "frame_bench: %s\n", e.what());
    return 1;
  }
}
