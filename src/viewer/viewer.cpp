#include "viewer/viewer.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>

#include "app/frame_builder.h"
#include "app/session.h"
#include "asset/gltf_loader.h"
#include "platform/gl_check.h"
#include "platform/glfw_window.h"
#include "platform/offscreen.h"
#include "platform/png_writer.h"
#include "render/renderer.h"
#include "viewer/glfw_input.h"
#include "viewer/screenshot.h"
#include "viewer/script_watch.h"

namespace gd {

namespace {

constexpr double kMessageSeconds = 4.0;  // how long a passing message stays
constexpr double kNoteSeconds = 2.5;     // how long a key's note ("frame: local") stays
constexpr double kWatchSeconds = 0.25;   // how often the --script file is looked at
constexpr double kMaxFrameGap = 0.25;    // longer stalls do not make an animation jump ahead

// Draws states into an offscreen framebuffer of the window's pixel size, then copies it to the
// window: the window shows exactly the pixels a screenshot (or --headless) writes.
class FrameTarget {
 public:
  FrameTarget(Renderer& renderer, const FontFace& font, int width, int height)
      : renderer_(renderer), font_(font), target_(std::max(1, width), std::max(1, height)) {}

  void resize(int width, int height) {
    if (width != target_.width() || height != target_.height()) target_.resize(width, height);
  }
  int width() const { return target_.width(); }
  int height() const { return target_.height(); }

  void draw(const DemoState& s, const Overlay& overlay) {
    target_.bind();
    for (const FrameData& f : build_frames(s, font_, target_.width(), target_.height(), overlay))
      renderer_.draw(f);
  }
  std::vector<std::uint8_t> read() const { return target_.read_rgba(); }

  void present(GlfwWindow& window) {
    target_.blit_to_window(target_.width(), target_.height());
    window.swap_buffers();
  }

 private:
  Renderer& renderer_;
  const FontFace& font_;
  Offscreen target_;
};

}  // namespace

int run_viewer(const Options& o, const std::string& model_path, const std::string& scenes_dir) {
  // 1. Everything that can be wrong with the input is found before a window opens.
  const Model model = load_model(model_path);
  Session session(list_scenes(scenes_dir));
  if (!o.script.empty()) session.play(load_script(o.script, Mode::Euler));

  // 2. Window, renderer, the framebuffer frames are drawn into.
  GlfwWindow window(o.width, o.height, "gimbal-demo");
  InputQueue input(window.handle());
  const std::shared_ptr<const FontFace> font = hud_font();
  Renderer renderer(model, font);
  int fw = 0, fh = 0;
  window.framebuffer_size(fw, fh);
  FrameTarget target(renderer, *font, fw, fh);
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
    target.draw(s, clean);
    gl_check("drawing a screenshot");
    // Opaque as the window shows it: the renderer never leaves alpha below 1.
    const std::vector<std::uint8_t> rgba = target.read();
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
  // An edited --script file plays again, back at its step; a broken edit leaves the old one.
  ScriptWatch watch(o.script);
  const auto reload = [&](const std::string& path) {
    try {
      if (session.reload(load_script(path, Mode::Euler))) show("reloaded " + path, false);
    } catch (const ScriptError& e) {
      show(std::string(e.what()) + " (the scene as it was goes on)", true);
    }
    return true;
  };
  bool dirty = true;
  std::string last_status;
  double last = glfwGetTime(), pending_ticks = 0.0;
  while (!glfwWindowShouldClose(window.handle())) {
    for (const Input& in : input.take()) {
      const Session::Result r = session.handle(in);
      if (r.quit) glfwSetWindowShouldClose(window.handle(), GLFW_TRUE);
      if (!r.screenshot.empty()) screenshot(session.state(), r.screenshot);
      if (!r.message.empty()) show(r.message, true);
      if (!r.note.empty() && r.message.empty()) {
        message = r.note;
        message_until = glfwGetTime() + kNoteSeconds;
      }
      dirty = dirty || r.changed || !r.screenshot.empty() || !r.note.empty();
    }
    if (watch.active() && watch.changed()) dirty |= reload(watch.path());
    if (glfwWindowShouldClose(window.handle())) break;
    if (input.take_redraw()) dirty = true;

    const double now = glfwGetTime();
    const double dt = std::min(now - last, kMaxFrameGap);
    last = now;
    long long ticks = 0;
    if (session.needs_time()) {
      pending_ticks += dt * kTicksPerSecond;
      ticks = static_cast<long long>(pending_ticks);
      pending_ticks -= static_cast<double>(ticks);
    } else {
      pending_ticks = 0.0;
    }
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
    if (dirty && fw > 0 && fh > 0) {  // a minimised window has no pixels
      target.resize(fw, fh);
      overlay.status = {status, message};
      if (status.empty() && message.empty()) overlay.status.clear();
      target.draw(session.state(), overlay);
      target.present(window);
      dirty = false;
    }

    // An idle demo sleeps in the event queue; only animations and waits tick at 60 Hz.
    if (session.needs_time())
      glfwWaitEventsTimeout(1.0 / kTicksPerSecond);
    else if (!message.empty())
      glfwWaitEventsTimeout(std::min(std::max(0.01, message_until - now),
                                     watch.active() ? kWatchSeconds : 1e9));
    else if (watch.active())
      glfwWaitEventsTimeout(kWatchSeconds);
    else
      glfwWaitEvents();
  }
  return 0;
}

}  // namespace gd
