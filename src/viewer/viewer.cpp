#include "viewer/viewer.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>

#include "app/frame_builder.h"
#include "app/session.h"
#include "asset/gltf_loader.h"
#include "platform/gl_check.h"
#include "platform/glfw_window.h"
#include "platform/png_writer.h"
#include "viewer/frame_target.h"
#include "viewer/glfw_input.h"
#include "viewer/model_watch.h"

namespace gd {

namespace {

constexpr double kMessageSeconds = 4.0;  // how long a passing message stays
constexpr double kMaxFrameGap = 0.25;    // longer stalls do not make an animation jump ahead

}  // namespace

int run_viewer(const Options& o, const std::string& model_path, const std::string& scenes_dir) {
  // 1. Everything that can be wrong with the input is found before a window opens.
  const Model model = load_model(model_path);
  Session session(list_scenes(scenes_dir));
  if (!o.script.empty()) session.play(load_script(o.script, Mode::Euler));

  // 2. Window, renderer, the framebuffer frames are drawn into.
  GlfwWindow window(o.width, o.height, "gimbal-demo");
  InputQueue input(window.handle());
  enable_gl_debug_from_environment();  // GIMBAL_GL_DEBUG=1, as headless
  FrameTarget target(window, model, hud_font());
  ModelWatch model_watch(model_path, target, [] { glfwPostEmptyEvent(); });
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
    try {
      show("wrote " + target.screenshot(s, overlay, path, next_number), false);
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
  double last = glfwGetTime(), pending_ticks = 0.0;
  while (!glfwWindowShouldClose(window.handle())) {
    for (const Input& in : input.take()) {
      const Session::Result r = session.handle(in);
      if (r.quit) glfwSetWindowShouldClose(window.handle(), GLFW_TRUE);
      if (!r.screenshot.empty()) screenshot(session.state(), r.screenshot);
      if (!r.message.empty()) show(r.message, true);
      dirty = dirty || r.changed || !r.screenshot.empty();
    }
    if (glfwWindowShouldClose(window.handle())) break;
    if (const ModelWatch::Result m = model_watch.poll(); !m.message.empty()) {
      show(m.message, m.error);
      dirty = true;
    }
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
    if (dirty && target.fit()) {  // a minimised window has no pixels
      if (const std::string note = target.take_note(); !note.empty()) show(note, false);
      overlay.status = {status, message};
      if (status.empty() && message.empty()) overlay.status.clear();
      target.draw(session.state(), overlay);
      target.present();
      dirty = false;
    }

    // An idle demo sleeps in the event queue; only animations and waits tick at 60 Hz.
    if (session.needs_time())
      glfwWaitEventsTimeout(1.0 / kTicksPerSecond);
    else if (!message.empty())
      glfwWaitEventsTimeout(std::max(0.01, message_until - now));
    else
      glfwWaitEvents();
  }
  return 0;
}

}  // namespace gd
