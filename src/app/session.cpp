#include "app/session.h"

#include "app/animation.h"

namespace gd {

Session::Session(std::vector<SceneFile> scenes) : scenes_(std::move(scenes)) {}

std::vector<std::string> Session::scene_titles() const {
  std::vector<std::string> t;
  for (const SceneFile& s : scenes_) t.push_back(s.title);
  return t;
}

void Session::play(Script script) {
  player_ = Player(std::move(script));
  scene_ = 0;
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
    player_ = Player(std::move(script));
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
  r.changed = true;
  return r;
}

Session::Result Session::handle(const Input& in) {
  if (const DriverAction* a = std::get_if<DriverAction>(&in)) return act(*a);
  return handle(std::get<Command>(in));
}

Session::Result Session::act(const DriverAction& a) {
  Result r;
  switch (a.kind) {
    case DriverAction::Kind::Quit: r.quit = true; break;
    case DriverAction::Kind::Screenshot: r.screenshot = a.path.empty() ? "*" : a.path; break;
    case DriverAction::Kind::Step:
      if (player_.empty() || player_.finished(state_)) break;
      player_.skip(state_);
      r.changed = true;
      break;
    case DriverAction::Kind::Scene: return choose_scene(a);
    case DriverAction::Kind::Wait: break;  // scripts only: the player waits
  }
  return r;
}

Session::Result Session::handle(const Command& c) {
  Result r;
  r.message = apply(state_, c);
  r.changed = r.message.empty();
  return r;
}

Session::Result Session::advance(long long ticks, const ScreenshotFn& shot) {
  Result r;
  try {
    r.changed = player_.run(state_, ticks, shot);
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
  else
    s = "script " + player_.name();
  if (player_.finished(state_)) return s + " | end";
  if (player_.paused_at_step())
    return s + " | step " + std::to_string(player_.steps_done()) + "/" +
           std::to_string(player_.steps_total()) + ": Space for the next";
  return s + " | playing (Space skips)";
}

}  // namespace gd
