#include "viewer/viewer.h"

#include <GLFW/glfw3.h>
#include <glad/gl.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "app/scene_builder.h"
#include "app/session.h"
#include "asset/gltf_loader.h"
#include "platform/gl_check.h"
#include "platform/glfw_window.h"
#include "platform/offscreen.h"
#include "platform/png_writer.h"
#include "render/renderer.h"
#include "viewer/frame_clock.h"
#include "viewer/glfw_input.h"
#include "viewer/screenshot.h"

namespace gd {

namespace {

constexpr double kMessageSeconds = 4.0;  // how long a passing message stays
constexpr double kMaxFrameGap = 0.25;    // longer stalls do not make an animation jump ahead

// Draws frames straight into the window's back buffer, and screenshots into an offscreen
// framebuffer of the same pixel size (made at the first screenshot) that is read back. Both are
// the same frames through the same renderer, so the window shows the pixels a screenshot (or
// --headless) writes. (Drawing every frame offscreen and copying it to the window cost llvmpipe
// as much as the frame itself: a 9 ms glBlitFramebuffer in a 22 ms frame at 1280x720 under Xvfb.)
class FrameTarget {
 public:
  FrameTarget(Renderer& renderer, int width, int height) : renderer_(renderer) {
    resize(width, height);
  }

  void resize(int width, int height) {
    width_ = std::max(1, width);
    height_ = std::max(1, height);
  }
  int width() const { return width_; }
  int height() const { return height_; }

  void present(GlfwWindow& window, const DemoState& s, const Overlay& overlay) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    draw(s, overlay);
    gl_check("drawing a frame");
    window.swap_buffers();
  }

  // RGBA, rows bottom-up.
  std::vector<std::uint8_t> shoot(const DemoState& s, const Overlay& overlay) {
    if (!shot_) shot_ = std::make_unique<Offscreen>(width_, height_);
    shot_->resize(width_, height_);  // binds it
    draw(s, overlay);
    gl_check("drawing a screenshot");
    std::vector<std::uint8_t> rgba = shot_->read_rgba();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return rgba;
  }

 private:
  void draw(const DemoState& s, const Overlay& overlay) {
    glViewport(0, 0, width_, height_);
    for (const FrameData& f : build_frames(s, width_, height_, overlay)) renderer_.draw(f);
  }

  Renderer& renderer_;
  int width_ = 1, height_ = 1;
  std::unique_ptr<Offscreen> shot_;
};

// GIMBAL_FRAME_STATS=1: when an animation ends, print how many frames it presented and how
// evenly (tests/bench/run_benchmarks.sh reads this).
class FrameReport {
 public:
  FrameReport() {
    const char* env = std::getenv("GIMBAL_FRAME_STATS");
    on_ = env && std::strcmp(env, "1") == 0;
  }
  void presented(double now) { stats_.presented(now); }
  void animation_ended() {
    const std::string line = stats_.finish();
    if (on_ && !line.empty()) {
      std::printf("gimbal-demo: %s\n", line.c_str());
      std::fflush(stdout);
    }
  }

 private:
  bool on_ = false;
  FrameStats stats_;
};

// An idle demo sleeps in the event queue (until a passing message expires, if one shows). While
// time passes, right after a frame the loop only polls (with vsync the swap already waited for
// the display, and the next refresh needs the next frame now); otherwise it sleeps until the next
// tick is due on the tick grid, not a full tick after the frame.
void wait_for_events(bool needs_time, bool presented, const FrameClock& clock, bool message_shows,
                     double message_until) {
  const double now = glfwGetTime();
  if (needs_time) {
    const double wait = presented ? 0.0 : clock.until_next(now);
    if (wait > 0.0)
      glfwWaitEventsTimeout(wait);
    else
      glfwPollEvents();
  } else if (message_shows) {
    glfwWaitEventsTimeout(std::max(0.01, message_until - now));
  } else {
    glfwWaitEvents();
  }
}

}  // namespace

int run_viewer(const Options& o, const std::string& model_path, const std::string& scenes_dir) {
  // 1. Everything that can be wrong with the input is found before a window opens.
  Model model = load_model(model_path);
  Session session(list_scenes(scenes_dir));
  if (!o.script.empty()) session.play(load_script(o.script, Mode::Euler));

  // 2. Window, renderer, the framebuffer frames are drawn into.
  GlfwWindow window(o.width, o.height, "gimbal-demo");
  InputQueue input(window.handle());
  Renderer renderer(model, GIMBAL_FONT);
  model = Model();  // uploaded: the CPU copy of a large model need not stay for the lecture
  int fw = 0, fh = 0;
  window.framebuffer_size(fw, fh);
  FrameTarget target(renderer, fw, fh);
  std::printf("gimbal-demo: %s; %zu lecture scenes in %s; H or F1 lists the keys\n",
              window.description().c_str(), session.scenes().size(), scenes_dir.c_str());
  std::fflush(stdout);

  Overlay overlay;
  overlay.scenes = session.scene_titles();
  std::string message;
  double message_until = 0.0;
  const auto show = [&](const std::string& m, bool error) {
    std::fprintf(error ? stderr : stdout, "gimbal-demo: %s\n", m.c_str());
    std::fflush(error ? stderr : stdout);
    message = m;
    message_until = glfwGetTime() + kMessageSeconds;
  };

  // 3. Screenshots: the state drawn without the viewer's own status lines, read back, written.
  int next_number = 1;
  const auto screenshot = [&](const DemoState& s, const std::string& path) {
    Overlay clean = overlay;
    clean.status.clear();
    // Opaque as the window shows it: the renderer never leaves alpha below 1.
    const std::vector<std::uint8_t> rgba = target.shoot(s, clean);
    try {
      std::string written = path;
      if (path == "*")
        written = save_numbered_png(".", "gimbal-demo", target.width(), target.height(), rgba,
                                    next_number);
      else
        write_png(path, target.width(), target.height(), rgba);
      show("wrote " + written, false);
    } catch (const OutputError& e) {
      show(e.what(), true);  // a full disk should not end the lecture
    }
  };

  // 4. Events -> commands -> state; time -> the script; draw only when something changed.
  // The starting script's untimed lines run first, before any key that is already queued.
  if (const Session::Result r = session.advance(0, screenshot); !r.message.empty())
    show(r.message, true);
  bool dirty = true;
  std::string last_status;
  FrameClock clock(kTicksPerSecond, kMaxFrameGap);
  FrameReport report;
  while (!glfwWindowShouldClose(window.handle())) {
    for (const Command& c : input.take()) {
      const Session::Result r = session.handle(c);
      if (r.quit) glfwSetWindowShouldClose(window.handle(), GLFW_TRUE);
      if (!r.screenshot.empty()) screenshot(session.state(), r.screenshot);
      if (!r.message.empty()) show(r.message, true);
      dirty = dirty || r.changed || !r.screenshot.empty();
    }
    if (glfwWindowShouldClose(window.handle())) break;
    if (input.take_redraw()) dirty = true;

    const double now = glfwGetTime();
    long long ticks = 0;
    if (session.needs_time())
      ticks = clock.take(now);
    else
      clock.stop();
    const Session::Result r = session.advance(ticks, screenshot);
    if (!r.message.empty()) show(r.message, true);
    dirty = dirty || r.changed;

    const std::string status = session.status();
    if (status != last_status) dirty = true;
    last_status = status;
    if (!message.empty() && now >= message_until) {
      message.clear();
      dirty = true;
    }
    window.framebuffer_size(fw, fh);
    bool presented = false;
    if (dirty && fw > 0 && fh > 0) {  // a minimised window has no pixels
      target.resize(fw, fh);
      overlay.status = {status, message};
      if (status.empty() && message.empty()) overlay.status.clear();
      target.present(window, session.state(), overlay);
      dirty = false;
      presented = true;
      if (ticks > 0) report.presented(glfwGetTime());
    }
    if (!session.needs_time()) report.animation_ended();
    wait_for_events(session.needs_time(), presented, clock, !message.empty(), message_until);
  }
  report.animation_ended();
  return 0;
}

}  // namespace gd
