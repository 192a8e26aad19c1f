#include "viewer/viewer.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "app/screen/frame_builder.h"
#include "app/screen/grab_view.h"
#include "app/session/session.h"
#include "asset/gltf_loader.h"
#include "platform/gl_check.h"
#include "platform/glfw_window.h"
#include "platform/heap.h"
#include "platform/offscreen.h"
#include "platform/png_writer.h"
#include "render/renderer.h"
#include "viewer/file_watch.h"
#include "viewer/frame_clock.h"
#include "viewer/frame_target.h"
#include "viewer/glfw_input.h"
#include "viewer/model_watch.h"
#include "viewer/window_recorder.h"

namespace gd {

namespace {

constexpr double kMessageSeconds = 4.0;  // how long a passing message stays
constexpr double kNoteSeconds = 2.5;     // how long a key's note ("frame: local") stays
constexpr double kMaxFrameGap = 0.25;    // longer stalls do not make an animation jump ahead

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
// `wake_by` (> 0): wake by then at the latest (a message expires). Files watched wake the loop
// themselves (glfwPostEmptyEvent).
void wait_for_events(bool needs_time, bool presented, const FrameClock& clock, double wake_by) {
  const double now = glfwGetTime();
  if (needs_time) {
    const double wait = presented ? 0.0 : clock.until_next(now);
    if (wait > 0.0) glfwWaitEventsTimeout(wait);
    else glfwPollEvents();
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
  Viewer(const Options& o, const std::string& model_path, const Model& model, Session& session,
         GlfwWindow& window)
      : session_(session),
        window_(window),
        input_(window.handle()),
        target_(window, model, hud_font()),
        model_watch_(model_path, target_, [] { glfwPostEmptyEvent(); }),
        clock_(kTicksPerSecond, kMaxFrameGap) {
    overlay_.scenes = session.scene_titles();
    overlay_.model_reach = target_.model_reach();
    if (!o.script.empty())
      script_watch_ = std::make_unique<FileWatch>(o.script, [] { glfwPostEmptyEvent(); });
    script_path_ = o.script;
    input_.set_view_map([this](const glm::dvec2& at) { return view_point(at.x, at.y); });
  }

  void run() {
    // The starting script's untimed lines run first, before any key that is already queued.
    const Session::Result first = session_.advance(0, shot());
    if (!first.message.empty()) show(first.message, true);
    record(first.records);
    while (!glfwWindowShouldClose(window_.handle())) {
      take_input();
      if (glfwWindowShouldClose(window_.handle())) break;
      const long long ticks = pass_time();
      const bool presented = draw_if_needed(ticks);
      if (!session_.needs_time()) report_.animation_ended();
      if (!presented) {
        if (const std::string m = recorder_.idle(glfwGetTime()); !m.empty()) show(m, true);
      }
      wait_for_events(session_.needs_time(), presented, clock_, wake_by());
    }
    report_.animation_ended();
    if (const std::string m = recorder_.finish(glfwGetTime()); !m.empty())
      show(m, m.rfind("wrote ", 0) != 0);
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

  // The state drawn without the viewer's own status lines, read back, written. The ring under a
  // resting cursor is left out, as the cursor is: a screenshot shows the scene, not the hand
  // (a ring being dragged stays highlighted).
  void screenshot(const DemoState& s, const std::string& path) {
    DemoState shown = s;
    if (!(shown.drag && shown.drag->active)) shown.hover.reset();
    try {
      show("wrote " + target_.screenshot(shown, overlay_, path, next_number_), false);
    } catch (const OutputError& e) {
      show(e.what(), true);  // a full disk should not end the lecture
    }
  }

  // An edited --script file plays again, back at its step; a broken edit, or a removed file,
  // leaves the scene as it was loaded.
  void look_at_files() {
    if (const ModelWatch::Result m = model_watch_.poll(); !m.message.empty()) {
      overlay_.model_reach = target_.model_reach();
      show(m.message, m.error);
      dirty_ = true;
    }
    if (!script_watch_) return;
    const FileWatch::Change c = script_watch_->take();
    if (c == FileWatch::Change::None) return;
    dirty_ = true;
    if (c == FileWatch::Change::Gone) {
      show(script_path_ + ": the script file is gone (the scene as it was goes on)", true);
      return;
    }
    try {
      if (session_.reload(load_script(script_path_, Mode::Euler)))
        show("reloaded " + script_path_, false);
    } catch (const ScriptError& e) {
      show(std::string(e.what()) + " (the scene as it was goes on)", true);
    }
  }

  // The cursor (window coordinates) in view units of the 3D view it grabs (GrabView).
  std::optional<glm::dvec2> view_point(double x, double y) const {
    int ww = 1, wh = 1;
    glfwGetWindowSize(window_.handle(), &ww, &wh);
    const int fw = std::max(1, target_.width()), fh = std::max(1, target_.height());
    const glm::dvec2 pixel(x * fw / std::max(1, ww), y * fh / std::max(1, wh));
    return grab_view_.at(session_.state(), *hud_font(), overlay_, fw, fh, pixel);
  }

  // Events -> commands -> state.
  void take_input() {
    for (const Input& in : input_.take()) {
      const Session::Result r = session_.handle(in);
      if (r.quit) glfwSetWindowShouldClose(window_.handle(), GLFW_TRUE);
      if (!r.screenshot.empty()) screenshot(session_.state(), r.screenshot);
      record(r.records);
      if (!r.message.empty()) show(r.message, true);
      if (!r.note.empty() && r.message.empty()) {
        message_ = r.note;
        message_until_ = glfwGetTime() + kNoteSeconds;
      }
      dirty_ = dirty_ || r.changed || !r.screenshot.empty() || !r.note.empty();
    }
    if (input_.take_redraw()) dirty_ = true;
    look_at_files();
  }

  // Script time passes while a scene needs it; returns the ticks handed out.
  long long pass_time() {
    long long ticks = 0;
    if (session_.needs_time()) ticks = clock_.take(glfwGetTime());
    else clock_.stop();
    const Session::Result r = session_.advance(ticks, shot());
    if (!r.message.empty()) show(r.message, true);
    record(r.records);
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
    if (!dirty_ || !target_.fit()) return false;  // a minimised window has no pixels
    if (const std::string note = target_.take_note(); !note.empty()) show(note, false);
    overlay_.status = {status, message_};
    if (status.empty() && message_.empty()) overlay_.status.clear();
    if (recorder_.active()) {
      // A recording leaves out the viewer's own lines, as a screenshot does: the frame is drawn
      // without them and read back, then drawn again with them for the window.
      Overlay recorded = overlay_;
      recorded.status.clear();
      target_.draw(session_.state(), recorded);
      const std::string m =
          recorder_.frame(target_.width(), target_.height(), target_.read_frame(), glfwGetTime());
      if (!overlay_.status.empty()) target_.draw(session_.state(), overlay_);
      if (!m.empty()) show(m, true);
    } else {
      target_.draw(session_.state(), overlay_);
    }
    target_.present();
    dirty_ = false;
    if (ticks > 0) report_.presented(glfwGetTime());
    return true;
  }

  // record start / stop; the first frame of a recording is drawn at once.
  void record(const std::vector<DriverAction>& records) {
    for (const DriverAction& a : records) {
      target_.fit();  // the frame's size as it is now: the recording's size
      const std::string m = recorder_.act(a, target_.width(), target_.height(), glfwGetTime());
      show(m, !recorder_.active() && m.rfind("wrote ", 0) != 0);
      dirty_ = true;
    }
  }

  // While recording, an idle window wakes twice a second so the video's repeats of the last
  // frame are written as time passes, not in one burst at the next redraw.
  double wake_by() const {
    double t = message_.empty() ? 0.0 : message_until_;
    if (recorder_.active()) {
      const double tick = glfwGetTime() + 0.5;
      t = t > 0.0 ? std::min(t, tick) : tick;
    }
    return t;
  }

  Session& session_;
  GlfwWindow& window_;
  InputQueue input_;
  FrameTarget target_;
  ModelWatch model_watch_;
  std::unique_ptr<FileWatch> script_watch_;
  std::string script_path_;
  FrameClock clock_;
  FrameReport report_;
  Overlay overlay_;
  mutable GrabView grab_view_;  // view_point's frame (of the drag's press)
  std::string message_, last_status_;
  double message_until_ = 0.0;
  int next_number_ = 1;
  bool dirty_ = true;
  WindowRecorder recorder_;
};

}  // namespace

int run_viewer(const Options& o, const std::string& model_path, const std::string& scenes_dir) {
  // 1. Everything that can be wrong with the input is found before a window opens.
  Model model = load_model(model_path);
  Session session(list_scenes(scenes_dir));
  if (!o.script.empty()) session.play(load_script(o.script, Mode::Euler));

  // 2. Window and renderer (the viewer's frame target holds it; a replaced model file is
  // loaded again, viewer/model_watch.h).
  GlfwWindow window(o.width, o.height, "gimbal-demo");
  enable_gl_debug_from_environment();  // GIMBAL_GL_DEBUG=1, as headless
  Viewer viewer(o, model_path, model, session, window);
  model = Model();  // uploaded: the CPU copy of a large model need not stay for the lecture
  return_freed_memory();
  std::printf("gimbal-demo: %s; %zu lecture scenes in %s; H or F1 lists the keys\n",
              window.description().c_str(), session.scenes().size(), scenes_dir.c_str());
  std::fflush(stdout);

  // 3. The lecture: events and time until Esc or the window closes.
  viewer.run();
  return 0;
}

}  // namespace gd
