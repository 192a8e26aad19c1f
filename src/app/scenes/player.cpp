#include "app/scenes/player.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "app/scenes/animation.h"
#include "app/state/motion.h"
#include "app/state/plot_history.h"

namespace gd {

Player::Player(Script script) : script_(std::move(script)) {
  for (const ScriptLine& l : script_.lines)
    steps_total_ += l.action() && l.action()->kind == DriverAction::Kind::Step;
}

void Player::set_time_limit(double seconds) {
  limit_s_ = seconds;
  deadline_ = std::chrono::steady_clock::now() +
              std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                  std::chrono::duration<double>(seconds));
}

void Player::check_time() const {
  if (limit_s_ <= 0 || std::chrono::steady_clock::now() < deadline_) return;
  const int line = next_ > 0 ? script_.lines[next_ - 1].line : 0;
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%g", limit_s_);
  throw ScriptError(script_.name + ":" + std::to_string(line) + ": still running after " + seconds +
                    " s, the time limit for one script (--time-limit)");
}

bool Player::run(DemoState& s, long long ticks, const ScreenshotFn& shot) {
  // With a time limit, a long `repeat` line is stopped inside too (app/state/motion.h).
  struct Guard {
    LongWorkCheck previous;
    bool set = false;
    ~Guard() {
      if (set) set_long_work_check(std::move(previous));
    }
  } guard;
  if (limit_s_ > 0) {
    guard.previous = set_long_work_check([this] { check_time(); });
    guard.set = true;
  }
  bool changed = false;
  for (;;) {
    check_time();
    if (s.animation) {
      if (ticks <= 0) return changed;
      advance_animation(s);
      --ticks;
      changed = true;
      continue;
    }
    if (wait_left_ > 0) {
      const long long n = std::min(ticks, wait_left_);
      wait_left_ -= n;
      ticks -= n;
      pass_time(s, n);
      if (wait_left_ > 0) return changed;
      continue;
    }
    if (at_step_ || next_ >= script_.lines.size()) return changed;
    const ScriptLine& l = script_.lines[next_++];
    const std::string where = script_.name + ":" + std::to_string(l.line) + ": ";
    if (const DriverAction* a = l.action()) {
      act(*a, s, shot, where);
      continue;
    }
    // parse_script checked the modes; a key may have changed the mode since.
    if (const std::string p = apply(s, *l.command()); !p.empty()) throw ScriptError(where + p);
    changed = true;
  }
}

void Player::act(const DriverAction& a, const DemoState& s, const ScreenshotFn& shot,
                 const std::string& where) {
  switch (a.kind) {
    case DriverAction::Kind::Screenshot:
      if (!shot)
        throw ScriptError(where +
                          "'screenshot' needs a renderer (run with --headless or in the window)");
      shot(s, a.path);
      break;
    case DriverAction::Kind::Wait: wait_left_ = ticks_for(a.seconds); break;
    case DriverAction::Kind::Step:
      at_step_ = true;
      ++steps_done_;
      break;
    case DriverAction::Kind::Record:
      if (!record_allowed_)
        throw ScriptError(where + "'record' records the window; headless, use --record FILE");
      records_.push_back(a);
      break;
    case DriverAction::Kind::Scene:
    case DriverAction::Kind::Quit: break;  // keys only: a script cannot give them
  }
}

void Player::seek_step(int n) {
  next_ = 0;
  steps_done_ = 0;
  wait_left_ = 0;
  at_step_ = false;
  if (n <= 0) return;
  while (next_ < script_.lines.size() && steps_done_ < n) {
    const DriverAction* a = script_.lines[next_++].action();
    if (a && a->kind == DriverAction::Kind::Step) ++steps_done_;
  }
  if (steps_done_ == n && n <= steps_total_) at_step_ = true;
  else next_ = script_.lines.size();
}

void Player::skip(DemoState& s) {
  if (at_step_) {
    at_step_ = false;
    s.caption_view.reset();  // a step's view ties its own captions only
    return;
  }
  wait_left_ = 0;
  finish_animation(s);
}

}  // namespace gd
