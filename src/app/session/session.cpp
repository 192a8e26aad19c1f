#include "app/session/session.h"

#include <algorithm>
#include <limits>

#include "app/scenes/animation.h"
#include "app/state/drag.h"
#include "app/state/plot_history.h"

namespace gd {

Session::Session(std::vector<SceneFile> scenes) : scenes_(std::move(scenes)) {}

std::vector<std::string> Session::scene_titles() const {
  std::vector<std::string> t;
  for (const SceneFile& s : scenes_) t.push_back(s.title);
  return t;
}

void Session::start(Script script) {
  start_ = state_;
  // Each step's state, as headless gives it: every line before it run, waits and animations done.
  at_step_.clear();
  Player dry(script);
  dry.allow_record();  // (the dry run's are dropped)
  DemoState s = start_;
  const ScreenshotFn no_screenshot = [](const DemoState&, const std::string&) {};
  while (!dry.finished(s)) {
    dry.run(s, std::numeric_limits<long long>::max(), no_screenshot);
    if (dry.paused_at_step()) {
      at_step_.push_back(s);
      dry.skip(s);
    }
  }
  at_step_.push_back(s);
  player_ = Player(std::move(script));
  player_.allow_record();
}

void Session::play(Script script) {
  scene_ = 0;
  start(std::move(script));
}

bool Session::reload(Script script) {
  if (scene_ != 0 || player_.name() != script.name) return false;  // a lecture scene plays
  const int at = player_.paused_at_step() ? player_.steps_done() : 0;
  state_ = start_;
  start(std::move(script));
  // Back at the step it was at (or the last one the edited script has), else from the start.
  if (at > 0) go_to_step(std::min(at, player_.steps_total()));
  return true;
}

void Session::go_to_step(int n) {
  player_.seek_step(n);
  const int last = player_.steps_total() + 1;  // at_step_ ends with the end state
  state_ = n <= 0 ? start_ : at_step_[static_cast<size_t>(std::min(n, last) - 1)];
}

bool Session::playing() const {
  return !player_.empty() && !player_.finished(state_) && !player_.paused_at_step();
}

Session::Result Session::start_scene(int number) {
  Result r;
  const int n = static_cast<int>(scenes_.size());
  if (number < 1 || number > n) {
    r.message = "no lecture scene " + std::to_string(number) + " (there " +
                (n == 1 ? "is 1" : "are " + std::to_string(n)) + ")";
    return r;
  }
  try {
    Script script = load_script(scenes_[static_cast<size_t>(number - 1)].path, Mode::Euler);
    // Every scene starts from the same state, whatever the lecturer did before (HUD size stays).
    start_over(state_);
    start(std::move(script));
    scene_ = number;
    r.changed = true;
  } catch (const ScriptError& e) {
    r.message = e.what();
  }
  return r;
}

Session::Result Session::choose_scene(const DriverAction& a) {
  Result r;
  const int n = static_cast<int>(scenes_.size());
  if (a.step != 0) {
    if (n == 0) {
      r.message = "no lecture scenes found";
      return r;
    }
    return start_scene((scene_ - 1 + a.step + n) % n + 1);
  }
  if (a.scene > 0) return start_scene(a.scene);
  // 0: leave the scene where it is; its animation ends, its caption goes.
  player_ = Player();
  scene_ = 0;
  finish_animation(state_);
  state_.caption.clear();
  state_.caption_earlier = false;
  state_.caption_view.reset();
  r.changed = true;
  return r;
}

Session::Result Session::step_forward() {
  Result r;
  if (player_.empty() || player_.finished(state_)) return r;
  r.changed = true;
  if (player_.paused_at_step()) {
    // The step's own picture, whatever keys did since; then on through the script.
    state_ = at_step_[static_cast<size_t>(player_.steps_done() - 1)];
    player_.skip(state_);
    return r;
  }
  player_.skip(state_);  // the wait or the animation in progress ends
  return r;
}

Session::Result Session::step_back() {
  Result r;
  if (player_.empty()) return r;
  const int at = player_.steps_done();
  // From a step: the one before it; while a scene plays towards step n + 1: step n again.
  if (player_.paused_at_step()) go_to_step(at - 1);
  else go_to_step(player_.finished(state_) ? player_.steps_total() : at);
  r.changed = true;
  return r;
}

Session::Result Session::handle(const Input& in) {
  // A presenter's blank: while the screen is black, any key (B and '.' too) only brings the
  // picture back, so the audience sees the step it was shown, not one a key moved on to.
  if (state_.blank) {
    state_.blank = false;
    Result r;
    r.changed = true;
    return r;
  }
  if (const DriverAction* a = std::get_if<DriverAction>(&in)) return act(*a);
  return handle(std::get<Command>(in));
}

Session::Result Session::act(const DriverAction& a) {
  Result r;
  switch (a.kind) {
    case DriverAction::Kind::Quit: r.quit = true; break;
    case DriverAction::Kind::Screenshot: r.screenshot = a.path.empty() ? "*" : a.path; break;
    case DriverAction::Kind::Step: return a.step < 0 ? step_back() : step_forward();
    case DriverAction::Kind::Scene: return choose_scene(a);
    case DriverAction::Kind::Wait: break;  // scripts only: the player waits
    case DriverAction::Kind::Record: r.records.push_back(a); break;
  }
  return r;
}

Session::Result Session::handle(const Command& c) { return run(c, false); }

Session::Result Session::run_line(const Command& c) { return run(c, true); }

Session::Result Session::run(const Command& c, bool script_line) {
  Result r;
  // A key in the middle of a scene: the scene first goes to its next step.
  if (playing() && c.verb->moves) go_to_step(player_.steps_done() + 1);
  const std::optional<Gimbal> hovered = state_.hover;
  // A key that changes the mode leaves the caption with the mode it was written for: it shows
  // again when that mode is back, or at the next step. A key that moves the state otherwise (a
  // turning key, G, O, R, U, a drag; not M, nor a grab without a move) may leave it untrue
  // ("LOCKED: ..." after a pitch key): it shows as "Earlier: ...", and the step as written again
  // at PgUp, PgDn. So does an orbit away from the view a caption was written for
  // (DemoState::caption_view). A script line (typed) takes the caption along, as a script does.
  const Mode caption_mode = state_.caption_mode;
  const auto grab_only = [&] {
    return c.verb == find_verb("drag") && (c.step == static_cast<int>(GrabStep::Press) ||
                                           c.step == static_cast<int>(GrabStep::Release));
  };
  const bool watch = !script_line && c.verb->moves && !state_.caption.empty() &&
                     !state_.caption_earlier && c.verb != find_verb("mode") && !grab_only();
  const std::string before = watch ? state_json(state_) : std::string();
  r.message = apply(state_, c);
  r.changed = r.message.empty();
  if (!script_line) state_.caption_mode = caption_mode;
  if (watch && r.changed && state_json(state_) != before) state_.caption_earlier = true;
  // A caption written for its view ("from the front") after the camera has turned away from it.
  if (!script_line && r.changed && state_.caption_view &&
      view_angle_deg(state_.camera, *state_.caption_view) > kCaptionViewDeg)
    state_.caption_earlier = true;
  // The viewer sends a hover for every mouse move: the picture changes only with the ring lit.
  if (r.changed && c.verb == find_verb("hover") && state_.hover == hovered) r.changed = false;
  if (r.changed) r.note = feedback(state_, c);
  return r;
}

void Session::show(const DemoState& s) {
  player_ = Player();
  scene_ = 0;
  state_ = s;
}

Session::Result Session::open_step(int n) {
  Result r;
  if (player_.empty()) return r;
  go_to_step(std::max(0, n));
  r.changed = true;
  return r;
}

// Only the scene's own time (its waits and animations) moves the plots: while it rests at a step,
// or nothing moves, the chart and its scale hold still for as long as the lecturer talks.
bool Session::needs_time() const { return player_.needs_time(state_); }

Session::Result Session::advance(long long ticks, const ScreenshotFn& shot) {
  Result r;
  try {
    r.changed = player_.run(state_, ticks, shot);
    r.records = player_.take_records();
    // At a step the picture is the step's own (the same state the lines gave, by construction).
    if (player_.paused_at_step() && r.changed)
      state_ = at_step_[static_cast<size_t>(player_.steps_done() - 1)];
  } catch (const ScriptError& e) {
    r.message = e.what();
    player_ = Player();
    scene_ = 0;
    r.changed = true;
  }
  return r;
}

std::string Session::status() const {
  if (player_.empty()) return {};
  std::string s;
  if (scene_ > 0)
    s = "scene " + std::to_string(scene_) + "/" + std::to_string(scenes_.size()) + " " +
        scenes_[static_cast<size_t>(scene_ - 1)].title;
  else s = "script " + player_.name();
  if (player_.finished(state_)) return s + " | end";
  if (player_.paused_at_step())
    return s + " | step " + std::to_string(player_.steps_done()) + "/" +
           std::to_string(player_.steps_total()) + ": Space for the next";
  return s + " | playing (Space skips)";
}

}  // namespace gd
