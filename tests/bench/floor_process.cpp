// The floor for a one-shot render: the least a process can do that makes the same kind of file.
// Same backend, a context, an offscreen framebuffer of the same size, one clear, the same readback,
// gd::gl_check, and gd::write_png at gimbal-demo's default compression level.
//
//   bench_floor_process --backend egl|osmesa|auto --size WxH --out FILE.png|--no-png
//
// --no-png stops after the readback: the floor of everything but the PNG (the warm one-shot's
// baseline).
//
// Note: a cleared image is one colour, so its PNG is cheaper to filter and deflate than a scene's;
// the floor is a floor, not a like-for-like encode.
#include <glad/gl.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "bench_util.h"
#include "platform/context.h"
#include "platform/gl_check.h"
#include "platform/offscreen.h"
#include "platform/png_writer.h"

int main(int argc, char** argv) {
  std::string backend_text = "auto", out;
  gd::bench::Size size{1280, 720};
  bool png = true;
  for (int i = 1; i < argc; i += 2) {
    const std::string f = argv[i];
    if (f == "--no-png") {
      png = false;
      --i;  // takes no value
      continue;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "bench_floor_process: %s needs a value\n", f.c_str());
      return 2;
    }
    if (f == "--backend") {
      backend_text = argv[i + 1];
    } else if (f == "--size") {
      const auto s = gd::bench::parse_size(argv[i + 1]);
      if (!s) {
        std::fprintf(stderr, "bench_floor_process: bad size '%s'\n", argv[i + 1]);
        return 2;
      }
      size = *s;
    } else if (f == "--out") {
      out = argv[i + 1];
    } else {
      std::fprintf(stderr, "bench_floor_process: unknown argument '%s'\n", f.c_str());
      return 2;
    }
  }
  const auto backend = gd::parse_backend(backend_text);
  if (!backend || out.empty() == png) {
    std::fprintf(stderr,
                 "usage: bench_floor_process --backend egl|osmesa|auto --size WxH "
                 "--out FILE.png|--no-png\n");
    return 2;
  }
  try {
    const auto context = gd::create_headless_context(*backend);
    gd::Offscreen target(size.width, size.height);
    target.bind();
    glClearColor(0.11f, 0.12f, 0.15f, 1.0f);  // FrameData's default clear colour
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gd::gl_check("clearing");
    const std::vector<std::uint8_t> rgba = target.read_rgba();
    gd::gl_check("reading back");
    if (png) gd::write_png(out, size.width, size.height, rgba);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_floor_process: %s\n", e.what());
    return 1;
  }
}
