// Scene time for a recording. Output frame k shows the scene as it is k / fps seconds in: the
// script's waits and animations take their time, each `step` holds for step_hold seconds (as if
// the lecturer pressed Space after that long), and the final state holds for final_hold seconds,
// after which the recording ends. Time runs in the script's ticks (1/60 s, app/state/state.h), and
// frame k shows tick floor(k * 60 / fps): at 30 fps every other tick, at 24 fps ticks 0, 2, 5,
// 7, 10, ..., above 60 fps some ticks twice. A recording of T ticks has ceil(T * fps / 60)
// frames, so its length is the scene's time to within one frame.
#pragma once

#include "app/scenes/player.h"
#include "app/scenes/script.h"
#include "app/state/state.h"

namespace gd {

struct RecordTiming {
  int fps = 30;
  double step_hold_seconds = 1.5;
  double final_hold_seconds = 2.0;
};

class SceneClock {
 public:
  // Drives `player` on `state` (both must outlive the clock); `shot` gets the script's
  // screenshot lines as they come.
  SceneClock(Player& player, DemoState& state, const RecordTiming& timing, ScreenshotFn shot);

  // Moves the scene on to the next frame's time; false when the recording is over (then there
  // is no further frame). Throws ScriptError as Player::run does.
  bool next();

  long long frame() const { return frame_; }  // the frame next() moved to, from 0
  long long tick() const { return tick_; }    // the scene time it shows, in ticks
  // Whether the state changed since the previous frame (always true for frame 0): a frame that
  // did not change looks exactly like the one before, so it need not be drawn again.
  bool changed() const { return changed_; }
  // The tick the recording ends at (its length), once the script has finished; -1 before.
  long long end_tick() const { return end_tick_; }

 private:
  void settle();
  void advance_one_tick();

  Player& player_;
  DemoState& state_;
  ScreenshotFn shot_;
  int fps_;
  long long step_hold_ticks_;
  long long final_hold_ticks_;
  long long frame_ = -1;
  long long tick_ = 0;
  long long hold_left_ = 0;  // ticks left of a step's hold
  long long end_tick_ = -1;
  bool changed_ = false;
};

// How many frames a recording of `script` from `start` has: the script is played through once
// without drawing (screenshot lines are skipped). Throws ScriptError as the recording would.
long long count_frames(const Script& script, const DemoState& start, const RecordTiming& timing);

}  // namespace gd
