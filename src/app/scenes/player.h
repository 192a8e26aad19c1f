// Plays a parsed script over time: the same commands as run_script, but `wait`, `step` and the
// ticks of an animation take time that the caller hands out (the viewer: real time; headless: as
// much as it needs, so a scene renders its final state at once).
#pragma once

#include <chrono>
#include <string>

#include "app/scenes/script.h"

namespace gd {

class Player {
 public:
  Player() = default;
  explicit Player(Script script);

  // Runs lines until the script needs more time than `ticks`, waits at a `step` line, or ends.
  // Screenshot lines call `shot` (a screenshot line with no callback is a ScriptError). A line
  // the mode does not allow at run time (a key changed the mode) is a ScriptError too.
  // Returns whether the state changed.
  bool run(DemoState& s, long long ticks, const ScreenshotFn& shot);

  // The step key: releases a `step` pause, or else ends the wait or the animation in progress.
  void skip(DemoState& s);
  // Puts the player at its n-th `step` line (1-based), paused there, or at the start (0) or the
  // end (steps_total() + 1); the caller sets the state that goes with it.
  void seek_step(int n);

  // From now on, run() throws a ScriptError naming the line it is at once `seconds` have passed
  // (a batch's guard against a script that would run for hours).
  void set_time_limit(double seconds);

  bool paused_at_step() const { return at_step_; }
  bool needs_time(const DemoState& s) const { return wait_left_ > 0 || s.animation.has_value(); }
  bool finished(const DemoState& s) const {
    return next_ >= script_.lines.size() && !at_step_ && !needs_time(s);
  }
  bool empty() const { return script_.lines.empty(); }
  int steps_done() const { return steps_done_; }
  int steps_total() const { return steps_total_; }
  const std::string& name() const { return script_.name; }

  // `record` lines: only a driver that records (the viewer) allows them; it takes them after
  // each run(). Elsewhere a `record` line is a ScriptError.
  void allow_record() { record_allowed_ = true; }
  std::vector<DriverAction> take_records() { return std::move(records_); }

 private:
  void check_time() const;
  void act(const DriverAction& a, const DemoState& s, const ScreenshotFn& shot,
           const std::string& where);

  Script script_;
  size_t next_ = 0;
  bool at_step_ = false;
  long long wait_left_ = 0;
  int steps_done_ = 0;
  int steps_total_ = 0;
  bool record_allowed_ = false;
  double limit_s_ = 0;
  std::chrono::steady_clock::time_point deadline_{};
  std::vector<DriverAction> records_;
};

}  // namespace gd
