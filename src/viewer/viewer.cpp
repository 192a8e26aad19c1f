#include "viewer/viewer.h"

#include <GLFW/glfw3.h>
#include <glad/gl.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "app/frame_builder.h"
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
#include "viewer/script_watch.h"

namespace gd {

namespace {

constexpr double kMessageSeconds = 4.0;  // how long a passing message stays
constexpr double kNoteSeconds = 2.5;     // how long a key's note ("frame: local") stays
constexpr double kWatchSeconds = 0.25;   // how often the --script file is looked at
constexpr double kMaxFrameGap = 0.25;    // longer stalls do not make an animation jump ahead

// Draws frames straight into the window's back buffer, and screenshots into an offscreen
// framebuffer of the same pixel size (made at the first screenshot) that is read back. Both are
// the same frames through the same renderer, so the window shows the pixels a screenshot (or
// --headless) writes. (Drawing every frame offscreen and copying it to the window cost llvmpipe
// as much as the frame itself: a 9 ms glBlitFramebuffer in a 22 ms frame at 1280x720 under Xvfb.)
class FrameTarget {
 public:
  FrameTarget(Renderer& renderer, const FontFace& font, int width, int height)
      : renderer_(renderer), font_(font) {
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
    for (const FrameData& f : build_frames(s, font_, width_, height_, overlay)) renderer_.draw(f);
  }

  Renderer& renderer_;
  const FontFace& font_;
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
// `wake_by` (> 0): wake by then at the latest (a message expires, the script file is looked at).
void wait_for_events(bool needs_time, bool presented, const FrameClock& clock, double wake_by) {
  const double now = glfwGetTime();
  if (needs_time) {
    const double wait = presented ? 0.0 : clock.until_next(now);
    if (wait > 0.0)
      glfwWaitEventsTimeout(wait);
    else
      glfwPollEvents();
  } else if (wake_by > 0.0) {
    glfwWaitEventsTimeout(std::max(0.01, wake_by - now));
  } else {
    glfwWaitEvents();
  }
}


// The window loop's state: what the lecturer sees besides the demo state (passing messages and
// notes), the script file watched for edits, and the clock that hands out script time.
class Viewer {
 public:
  Viewer(const Options& o, Session& session, GlfwWindow& window, Renderer& renderer,
         const FontFace& font)
      : session_(session), window_(window), input_(window.handle()), watch_(o.script),
        target_(renderer, font, 1, 1), clock_(kTicksPerSecond, kMaxFrameGap) {
    overlay_.scenes = session.scene_titles();
  }

  void run() {
    // The starting script's untimed lines run first, before any key that is already queued.
    if (const Session::Result r = session_.advance(0, shot()); !r.message.empty())
      show(r.message, true);
    while (!glfwWindowShouldClose(window_.handle())) {
      take_input();
      if (glfwWindowShouldClose(window_.handle())) break;
      const long long ticks = pass_time();
      const bool presented = draw_if_needed(ticks);
      if (!session_.needs_time()) report_.animation_ended();
      wait_for_events(session_.needs_time(), presented, clock_, wake_by());
    }
    report_.animation_ended();
  }

 private:
  ScreenshotFn shot() {
    return [this](const DemoState& s, const std::string& path) { screenshot(s, path); };
  }

  void show(const std::string& m, bool error) {
    std::fprintf(error ? stderr : stdout, "gimbal-demo: %s\n", m.c_str());
    std::fflush(error ? stderr : stdout);
    message_ = m;
    message_until_ = glfwGetTime() + kMessageSeconds;
  }

  // The state drawn without the viewer's own status lines, read back, written.
  void screenshot(const DemoState& s, const std::string& path) {
    Overlay clean = overlay_;
    clean.status.clear();
    // Opaque as the window shows it: the renderer never leaves alpha below 1.
    const std::vector<std::uint8_t> rgba = target_.shoot(s, clean);
    try {
      std::string written = path;
      if (path == "*")
        written = save_numbered_png(".", "gimbal-demo", target_.width(), target_.height(), rgba,
                                    next_number_);
      else
        write_png(path, target_.width(), target_.height(), rgba);
      show("wrote " + written, false);
    } catch (const OutputError& e) {
      show(e.what(), true);  // a full disk should not end the lecture
    }
  }

  // Events -> commands -> state; an edited --script file plays again, back at its step (a
  // broken edit leaves the old one).
  void take_input() {
    for (const Input& in : input_.take()) {
      const Session::Result r = session_.handle(in);
      if (r.quit) glfwSetWindowShouldClose(window_.handle(), GLFW_TRUE);
      if (!r.screenshot.empty()) screenshot(session_.state(), r.screenshot);
      if (!r.message.empty()) show(r.message, true);
      if (!r.note.empty() && r.message.empty()) {
        message_ = r.note;
        message_until_ = glfwGetTime() + kNoteSeconds;
      }
      dirty_ = dirty_ || r.changed || !r.screenshot.empty() || !r.note.empty();
    }
    if (input_.take_redraw()) dirty_ = true;
    if (watch_.active() && watch_.changed()) {
      try {
        if (session_.reload(load_script(watch_.path(), Mode::Euler)))
          show("reloaded " + watch_.path(), false);
      } catch (const ScriptError& e) {
        show(std::string(e.what()) + " (the scene as it was goes on)", true);
      }
      dirty_ = true;
    }
  }

  // Script time passes while a scene needs it; returns the ticks handed out.
  long long pass_time() {
    long long ticks = 0;
    if (session_.needs_time())
      ticks = clock_.take(glfwGetTime());
    else
      clock_.stop();
    const Session::Result r = session_.advance(ticks, shot());
    if (!r.message.empty()) show(r.message, true);
    dirty_ = dirty_ || r.changed;
    return ticks;
  }

  // Draws only when something changed; returns whether a frame was presented.
  bool draw_if_needed(long long ticks) {
    const std::string status = session_.status();
    if (status != last_status_) dirty_ = true;
    last_status_ = status;
    if (!message_.empty() && glfwGetTime() >= message_until_) {
      message_.clear();
      dirty_ = true;
    }
    int fw = 0, fh = 0;
    window_.framebuffer_size(fw, fh);
    if (!dirty_ || fw <= 0 || fh <= 0) return false;  // a minimised window has no pixels
    target_.resize(fw, fh);
    overlay_.status = {status, message_};
    if (status.empty() && message_.empty()) overlay_.status.clear();
    target_.present(window_, session_.state(), overlay_);
    dirty_ = false;
    if (ticks > 0) report_.presented(glfwGetTime());
    return true;
  }

  double wake_by() const {
    double t = message_.empty() ? 0.0 : message_until_;
    if (watch_.active()) {
      const double look = glfwGetTime() + kWatchSeconds;
      t = t > 0.0 ? std::min(t, look) : look;
    }
    return t;
  }

  Session& session_;
  GlfwWindow& window_;
  InputQueue input_;
  ScriptWatch watch_;
  FrameTarget target_;
  FrameClock clock_;
  FrameReport report_;
  Overlay overlay_;
  std::string message_, last_status_;
  double message_until_ = 0.0;
  int next_number_ = 1;
  bool dirty_ = true;
};

}  // namespace

int run_viewer(const Options& o, const std::string& model_path, const std::string& scenes_dir) {
  // 1. Everything that can be wrong with the input is found before a window opens.
  Model model = load_model(model_path);
  Session session(list_scenes(scenes_dir));
  if (!o.script.empty()) session.play(load_script(o.script, Mode::Euler));

  // 2. Window and renderer.
  GlfwWindow window(o.width, o.height, "gimbal-demo");
  const std::shared_ptr<const FontFace> font = hud_font();
  Renderer renderer(model, font);
  model = Model();  // uploaded: the CPU copy of a large model need not stay for the lecture
  std::printf("gimbal-demo: %s; %zu lecture scenes in %s; H or F1 lists the keys\n",
              window.description().c_str(), session.scenes().size(), scenes_dir.c_str());
  std::fflush(stdout);

  // 3. The lecture: events and time until Esc or the window closes.
  Viewer(o, session, window, renderer, *font).run();
  return 0;
}

}  // namespace gd
