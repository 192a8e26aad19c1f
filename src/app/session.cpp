#include "app/session.h"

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
    Command defaults;
    defaults.kind = CommandKind::Defaults;
    apply(state_, defaults);
    player_ = Player(std::move(script));
    scene_ = number;
    r.changed = true;
  } catch (const ScriptError& e) {
    r.message = e.what();
  }
  return r;
}

Session::Result Session::handle(const Command& c) {
  Result r;
  switch (c.kind) {
    case CommandKind::Quit:
      r.quit = true;
      return r;
    case CommandKind::Screenshot:
      r.screenshot = c.text.empty() ? "*" : c.text;
      return r;
    case CommandKind::Step:
      if (player_.empty() || player_.finished(state_)) return r;
      player_.skip(state_);
      r.changed = true;
      return r;
    case CommandKind::Scene: {
      const int n = static_cast<int>(scenes_.size());
      if (c.step != 0) {
        if (n == 0) {
          r.message = "no lecture scenes found";
          return r;
        }
        return start_scene((scene_ - 1 + c.step + n) % n + 1);
      }
      if (c.repeat > 0) return start_scene(static_cast<int>(c.repeat));
      // 0: leave the scene where it is; its animation ends, its caption goes.
      player_ = Player();
      scene_ = 0;
      Command finish;
      finish.kind = CommandKind::Tick;
      finish.on = true;
      apply(state_, finish);
      Command caption;
      caption.kind = CommandKind::Caption;
      apply(state_, caption);
      r.changed = true;
      return r;
    }
    default:
      break;
  }
  if (const std::string p = mode_problem(c, state_.mode); !p.empty()) {
    r.message = p;
    return r;
  }
  apply(state_, c);
  r.changed = true;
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
