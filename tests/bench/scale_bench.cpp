// Where a one-shot render of a large model spends its time and memory, inside one process:
//
//   scale_bench --model FILE [--backend egl|osmesa] [--size 1280x720] [--frames 5]
//
// Phases, in the order gimbal-demo --headless runs them: context; load (file -> plain mesh data,
// gd::load_model); upload (the renderer's constructor: the model's buffers and textures; the CPU
// copy is then dropped, as gimbal-demo does; what does not depend on the model, the first GLSL
// compile and the font file, is paid beforehand by a renderer of one triangle); first frame (draw +
// readback, which pays llvmpipe's JIT for the shader variants the model needs); steady frame
// (median of --frames more). Peak is VmHWM, the process's peak resident memory, read at the end.
//
// Prints one line for people and one for run_benchmarks.sh:
//   @scale FILE triangles load_ms upload_ms first_ms steady_ms peak_kb
// Exit: 0, 1 on any error, 77 when the backend makes no context here.
#include <glad/gl.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>
#include <vector>

#include "app/screen/frame_builder.h"
#include "app/state/state.h"
#include "asset/gltf_loader.h"
#include "bench_util.h"
#include "platform/context.h"
#include "platform/gl_check.h"
#include "platform/heap.h"
#include "platform/offscreen.h"
#include "render/renderer.h"

namespace {

long peak_kb() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::atol(line.c_str() + 6);
  return -1;
}

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr,
               "scale_bench: %s\nusage: scale_bench --model FILE [--backend egl|osmesa] "
               "[--size WxH] [--frames N]\n",
               why);
  std::exit(2);
}

struct Args {
  std::string model_path;
  gd::Backend backend = gd::Backend::Egl;
  gd::bench::Size size{1280, 720};
  int frames = 5;
};

Args parse_args(int argc, char** argv) {
  Args a;
  std::string backend_text = "egl";
  for (int i = 1; i < argc; ++i) {
    const std::string f = argv[i];
    if (i + 1 >= argc) usage("every option takes a value");
    const std::string v = argv[++i];
    if (f == "--model") a.model_path = v;
    else if (f == "--backend") backend_text = v;
    else if (f == "--frames") a.frames = std::atoi(v.c_str());
    else if (f == "--size") {
      const auto s = gd::bench::parse_size(v);
      if (!s) usage("bad --size");
      a.size = *s;
    } else {
      usage("unknown option");
    }
  }
  const auto backend = gd::parse_backend(backend_text);
  if (a.model_path.empty() || !backend || a.frames < 1)
    usage("needs --model, a backend, frames >= 1");
  a.backend = *backend;
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  gd::keep_freed_memory();  // as gimbal-demo does
  const Args args = parse_args(argc, argv);
  const std::string& model_path = args.model_path;
  const gd::bench::Size size = args.size;
  const int frames = args.frames;
  try {
    std::unique_ptr<gd::GlContext> ctx;
    try {
      ctx = gd::create_headless_context(args.backend);
    } catch (const gd::ContextError& e) {
      std::printf("SKIPPED: %s\n", e.what());
      return 77;
    }
    double t = gd::bench::now_ms();
    const auto lap = [&t] {
      const double now = gd::bench::now_ms(), d = now - t;
      t = now;
      return d;
    };
    gd::Offscreen target(size.width, size.height);
    {
      gd::Model one;
      one.primitives.emplace_back();
      one.primitives[0].vertices = {{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}};
      one.primitives[0].indices = {0, 1, 2};
      const gd::Renderer warm(one, gd::hud_font());
    }
    lap();
    gd::Model model = gd::load_model(model_path);
    const double load = lap();
    std::size_t triangles = 0;
    for (const gd::Primitive& p : model.primitives) triangles += p.indices.size() / 3;
    gd::Renderer renderer(model, gd::hud_font());
    model = gd::Model();
    glFinish();
    gd::gl_check("uploading the model");
    const double upload = lap();
    const gd::DemoState state;
    const auto frame = [&] {
      target.bind();
      for (const gd::FrameData& f :
           gd::build_frames(state, *gd::hud_font(), size.width, size.height))
        renderer.draw(f);
      target.read_rgba();
      gd::gl_check("a frame");
    };
    frame();
    const double first = lap();
    std::vector<double> steady;
    for (int i = 0; i < frames; ++i) {
      frame();
      steady.push_back(lap());
    }
    const double steady_ms = gd::bench::median(steady);
    const long peak = peak_kb();
    std::printf(
        "%s: %zu triangles; load %.1f ms, upload %.1f ms, first frame %.1f ms, steady "
        "frame %.1f ms (median of %d), peak %.1f MiB\n",
        model_path.c_str(), triangles, load, upload, first, steady_ms, frames, peak / 1024.0);
    std::printf("@scale %s %zu %.2f %.2f %.2f %.2f %ld\n", model_path.c_str(), triangles, load,
                upload, first, steady_ms, peak);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scale_bench: %s\n", e.what());
    return 1;
  }
}
