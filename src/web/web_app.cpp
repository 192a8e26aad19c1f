#include "web/web_app.h"

#include <glad/gl.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "app/scenes/script.h"
#include "app/screen/layout.h"
#include "asset/fit.h"
#include "asset/gltf_loader.h"
#include "web/dom_keys.h"

namespace gd {

namespace {

constexpr double kMessageSeconds = 4.0;  // how long a passing message stays (as the desktop's)
constexpr double kMaxFrameGap = 0.25;    // a longer stall (a hidden tab) does not jump ahead

// Runs every line of `script` on the session as script lines given on their own (state commands
// and driver actions); the first message ends it.
Session::Result run_lines(Session& session, const Script& script) {
  Session::Result all;
  for (const ScriptLine& l : script.lines) {
    const Session::Result r =
        l.command() ? session.run_line(*l.command()) : session.act(*l.action());
    all.changed = all.changed || r.changed;
    if (!r.screenshot.empty()) all.screenshot = r.screenshot;
    all.records.insert(all.records.end(), r.records.begin(), r.records.end());
    all.note = r.note;
    if (!r.message.empty()) {
      all.message = r.message;
      break;
    }
  }
  return all;
}

}  // namespace

WebApp::WebApp(const std::string& model_path, const std::string& scenes_dir)
    : font_(hud_font()),
      model_(gd::load_model(model_path)),
      renderer_(std::make_unique<Renderer>(model_, font_)),
      session_(list_scenes(scenes_dir)),
      clock_(kTicksPerSecond, kMaxFrameGap),
      pointer_([this](const glm::dvec2& at) {
        return grab_view_.at(session_.state(), *font_, overlay_, std::max(1, last_width_),
                             std::max(1, last_height_), at);
      }) {
  overlay_.scenes = session_.scene_titles();
  overlay_.model_reach = asset::reach(model_);
}

void WebApp::show(const std::string& message) {
  std::fprintf(stderr, "gimbal-demo: %s\n", message.c_str());
  message_ = message;
  message_until_ = now_ + kMessageSeconds;
  dirty_ = true;
}

void WebApp::take_result(const Session::Result& r) {
  if (!r.screenshot.empty()) screenshot_ = true;
  for (const DriverAction& a : r.records) {
    // record start / stop from a script, or Shift+P turning it on and off
    const bool start = a.path.empty() ? !recording_ : !a.stop;
    if (start == recording_) continue;
    recording_ = start;
    actions_.push_back(
        {start ? PageAction::Kind::RecordStart : PageAction::Kind::RecordStop, "gimbal-demo.webm"});
  }
  if (!r.message.empty()) show(r.message);
  else if (!r.note.empty()) {
    message_ = r.note;
    message_until_ = now_ + kMessageSeconds / 2;
  }
  dirty_ = dirty_ || r.changed || !r.note.empty();
}

bool WebApp::frame(double now, int width, int height) {
  now_ = now;
  long long ticks = 0;
  if (session_.needs_time() && !held_) ticks = clock_.take(now);
  else clock_.stop();
  take_result(session_.advance(ticks, [this](const DemoState&, const std::string&) {
    screenshot_ = true;  // a script's screenshot line: the browser downloads the canvas
  }));
  const std::string status = session_.status();
  if (status != last_status_) dirty_ = true;
  last_status_ = status;
  if (!message_.empty() && now >= message_until_) {
    message_.clear();
    dirty_ = true;
  }
  if (width != last_width_ || height != last_height_) dirty_ = true;
  last_width_ = width;
  last_height_ = height;
  if (!(dirty_ || screenshot_) || width <= 0 || height <= 0) return false;

  Overlay overlay = overlay_;
  // A saved picture is the state alone, as the desktop's screenshot is: no status lines.
  if (!screenshot_ && !(status.empty() && message_.empty())) overlay.status = {status, message_};
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  for (const FrameData& f : build_frames(session_.state(), *font_, width, height, overlay))
    renderer_->draw(f);
  if (const GLenum e = glGetError(); e != GL_NO_ERROR)
    show("GL error 0x" + std::to_string(e) + " drawing the frame");
  if (screenshot_) {
    char name[32];
    std::snprintf(name, sizeof name, "gimbal-demo-%04d.png", next_number_++);
    actions_.push_back({PageAction::Kind::SavePng, name});
    screenshot_ = false;
    dirty_ = true;  // the status lines come back in the next frame
  } else {
    dirty_ = false;
  }
  ++frames_;
  return true;
}

std::string WebApp::run(const std::string& text) {
  try {
    const Script script = parse_script(text, "command line", session_.state().mode);
    const Session::Result r = run_lines(session_, script);
    take_result(r);
    return r.message;
  } catch (const ScriptError& e) {
    show(e.what());
    return e.what();
  }
}

std::string WebApp::run_script(const std::string& text, const std::string& name) {
  try {
    const Script script = parse_script(text, name, Mode::Euler);
    DemoState state;
    run_script_lines(script, state);
    session_.show(state);
    dirty_ = true;
    return "";
  } catch (const ScriptError& e) {
    show(e.what());
    return e.what();
  }
}

void WebApp::run_script_lines(const Script& script, DemoState& state) {
  gd::run_script(script, state, [](const DemoState&, const std::string&) {});
}

std::string WebApp::play(const std::string& text, const std::string& name) {
  try {
    session_.play(parse_script(text, name, Mode::Euler));
    dirty_ = true;
    return "";
  } catch (const ScriptError& e) {
    show(e.what());
    return e.what();
  }
}

std::string WebApp::open(int scene, int step) {
  DriverAction a;
  a.kind = DriverAction::Kind::Scene;
  a.scene = scene;
  Session::Result r = session_.act(a);
  if (r.message.empty() && step > 0) r = session_.open_step(step);
  take_result(r);
  return r.message;
}

std::string WebApp::load_model(const std::string& path) {
  try {
    Model m = gd::load_model(path);
    auto r = std::make_unique<Renderer>(m, font_);  // the old one stays until this one exists
    renderer_ = std::move(r);
    model_ = std::move(m);
    overlay_.model_reach = asset::reach(model_);
    show("loaded " + path);
    return "";
  } catch (const std::exception& e) {
    show(std::string(e.what()) + " (the model as it was stays)");
    return e.what();
  }
}

void WebApp::key(const std::string& code, Mods mods, KeyEvent event) {
  const Key k = key_from_dom(code);
  if (k == Key::Unknown) return;
  if (const auto in = map_key(k, mods, event)) take_result(session_.handle(*in));
}

void WebApp::pointer(PointerEvent e, PointerMap::Button b, bool shift, const glm::dvec2& at) {
  std::vector<Command> out;
  switch (e) {
    case PointerEvent::Press: pointer_.press(b, shift, at, out); break;
    case PointerEvent::Move: pointer_.move(at, out); break;
    case PointerEvent::Release: pointer_.release(b, at, out); break;
  }
  for (const Command& c : out) take_result(session_.handle(c));
}

void WebApp::drag(double dx, double dy) { take_result(session_.handle(drag_command(dx, dy))); }

void WebApp::wheel(double notches) { take_result(session_.handle(scroll_command(notches))); }

std::string WebApp::state_json() const { return gd::state_json(session_.state()); }

std::string WebApp::layout_json(int width, int height) const {
  const auto frames = build_frames(session_.state(), *font_, width, height, overlay_);
  return gd::layout_json(screen_layout(frames, width, height));
}

std::string WebApp::address() const {
  if (session_.scene() == 0) return "";
  return "scene=" + std::to_string(session_.scene()) +
         "&step=" + std::to_string(session_.steps_done());
}

void WebApp::context_restored() {
  // The lost context's objects are gone: deleting them (the old renderer) is an error WebGL
  // reports, and so may be what was drawn as the context went. None of it is the new one's.
  const auto forget_errors = [] {
    while (glGetError() != GL_NO_ERROR) {
    }
  };
  forget_errors();
  renderer_.reset();
  forget_errors();
  renderer_ = std::make_unique<Renderer>(model_, font_);
  dirty_ = true;
}

std::vector<WebApp::PageAction> WebApp::take_page_actions() {
  std::vector<PageAction> out;
  out.swap(actions_);
  return out;
}

}  // namespace gd
