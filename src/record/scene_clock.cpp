#include "record/scene_clock.h"

#include <cmath>
#include <stdexcept>

namespace gd {

namespace {

long long ticks_of(double seconds) { return std::llround(seconds * kTicksPerSecond); }

}  // namespace

SceneClock::SceneClock(Player& player, DemoState& state, const RecordTiming& timing,
                       ScreenshotFn shot)
    : player_(player),
      state_(state),
      shot_(std::move(shot)),
      fps_(timing.fps),
      step_hold_ticks_(ticks_of(timing.step_hold_seconds)),
      final_hold_ticks_(ticks_of(timing.final_hold_seconds)) {
  if (fps_ < 1) throw std::invalid_argument("SceneClock: fps must be at least 1");
  if (step_hold_ticks_ < 0 || final_hold_ticks_ < 0)
    throw std::invalid_argument("SceneClock: hold times must not be negative");
}

bool SceneClock::next() {
  const long long k = frame_ + 1;
  const long long target = k * kTicksPerSecond / fps_;
  changed_ = false;
  if (k == 0) {
    changed_ = true;
    settle();  // the lines before the first wait, animation or step happen at time 0
  }
  while (tick_ < target) advance_one_tick();
  if (end_tick_ >= 0 && target >= end_tick_) return false;
  frame_ = k;
  return true;
}

// Runs the lines that are due now; notes a step (its hold starts) or the end of the script.
void SceneClock::settle() {
  for (;;) {
    changed_ = player_.run(state_, 0, shot_) || changed_;
    if (player_.paused_at_step()) {
      if (step_hold_ticks_ > 0) {
        hold_left_ = step_hold_ticks_;
        return;
      }
      player_.skip(state_);
      continue;
    }
    if (end_tick_ < 0 && player_.finished(state_)) end_tick_ = tick_ + final_hold_ticks_;
    return;
  }
}

void SceneClock::advance_one_tick() {
  ++tick_;
  if (hold_left_ > 0) {
    if (--hold_left_ == 0) {
      player_.skip(state_);  // Space: the lines after the step run now
      settle();
    }
    return;
  }
  if (end_tick_ >= 0) return;  // the final hold
  // Not at a step and not finished: a wait or an animation is in progress, and takes this tick.
  changed_ = player_.run(state_, 1, shot_) || changed_;
  settle();
}

long long count_frames(const Script& script, const DemoState& start, const RecordTiming& timing) {
  DemoState state = start;
  Player player(script);
  SceneClock clock(player, state, timing, [](const DemoState&, const std::string&) {});
  long long frames = 0;
  while (clock.next()) ++frames;
  return frames;
}

}  // namespace gd
