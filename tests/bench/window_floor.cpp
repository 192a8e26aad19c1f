// The floor for the viewer's frame rate: a GLFW window like the viewer's (OpenGL 3.3 core, no
// stencil, vsync asked for) that only clears and presents, as fast as it can, for a while.
//
//   bench_window_floor --size WxH [--seconds 2]
//
// Prints one line for people and "@window_floor WxH frames seconds fps" for run_benchmarks.sh.
// Needs a display (run it under the same Xvfb as the viewer). Exit 1 without one.
#include <glad/gl.h>
// After glad; CMake defines GLFW_INCLUDE_NONE.
#include <GLFW/glfw3.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench_util.h"

int main(int argc, char** argv) {
  gd::bench::Size size{1280, 720};
  double seconds = 2.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--size") {
      const auto s = gd::bench::parse_size(argv[i + 1]);
      if (!s) return 2;
      size = *s;
    } else if (a == "--seconds") {
      seconds = std::atof(argv[i + 1]);
    } else {
      std::fprintf(stderr, "usage: bench_window_floor --size WxH [--seconds S]\n");
      return 2;
    }
  }
  if (glfwInit() != GLFW_TRUE) {
    std::fprintf(stderr, "bench_window_floor: no display\n");
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 0);
  glfwWindowHint(GLFW_STENCIL_BITS, 0);
  GLFWwindow* w = glfwCreateWindow(size.width, size.height, "bench_window_floor", nullptr, nullptr);
  if (!w) {
    std::fprintf(stderr, "bench_window_floor: cannot open a 3.3 core window\n");
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(w);
  if (gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress)) == 0) return 1;
  glfwSwapInterval(1);
  int frames = 0;
  const double t0 = glfwGetTime();
  double t = t0;
  while (t - t0 < seconds) {
    glClearColor(0.11f, 0.12f, 0.15f, 1.0f);  // FrameData's clear colour
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glfwSwapBuffers(w);
    glfwPollEvents();
    ++frames;
    t = glfwGetTime();
  }
  const double fps = frames / (t - t0);
  std::printf("window floor %dx%d: %d frames (clear + swap) in %.2f s: %.1f per second\n",
              size.width, size.height, frames, t - t0, fps);
  std::printf("@window_floor %dx%d %d %.3f %.1f\n", size.width, size.height, frames, t - t0, fps);
  const bool ok = glGetError() == GL_NO_ERROR;
  glfwDestroyWindow(w);
  glfwTerminate();
  return ok ? 0 : 1;
}
