#include "app/player.h"

#include <algorithm>
#include <stdexcept>

namespace gd {

Player::Player(Script script) : script_(std::move(script)) {
  for (const ScriptLine& l : script_.lines) steps_total_ += l.command.kind == CommandKind::Step;
}

bool Player::run(DemoState& s, long long ticks, const ScreenshotFn& shot) {
  bool changed = false;
  Command tick;
  tick.kind = CommandKind::Tick;
  for (;;) {
    if (s.animation) {
      if (ticks <= 0) return changed;
      apply(s, tick);
      --ticks;
      changed = true;
      continue;
    }
    if (wait_left_ > 0) {
      const long long n = std::min(ticks, wait_left_);
      wait_left_ -= n;
      ticks -= n;
      if (wait_left_ > 0) return changed;
      continue;
    }
    if (at_step_ || next_ >= script_.lines.size()) return changed;
    const ScriptLine& l = script_.lines[next_++];
    const std::string where = script_.name + ":" + std::to_string(l.line) + ": ";
    switch (l.command.kind) {
      case CommandKind::Screenshot:
        if (!shot)
          throw ScriptError(where +
                            "'screenshot' needs a renderer (run with --headless or in the window)");
        shot(s, l.command.text);
        break;
      case CommandKind::Wait:
        wait_left_ = ticks_for(l.command.seconds);
        break;
      case CommandKind::Step:
        at_step_ = true;
        ++steps_done_;
        break;
      default:
        // parse_script checked the modes; a key may have changed the mode since.
        if (const std::string p = mode_problem(l.command, s.mode); !p.empty())
          throw ScriptError(where + p);
        apply(s, l.command);
        changed = true;
        break;
    }
  }
}

void Player::skip(DemoState& s) {
  if (at_step_) {
    at_step_ = false;
    return;
  }
  wait_left_ = 0;
  if (s.animation) {
    Command finish;
    finish.kind = CommandKind::Tick;
    finish.on = true;
    apply(s, finish);
  }
}

}  // namespace gd
