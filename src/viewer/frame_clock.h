// The viewer's animation clock and frame counter. No GLFW here: the loop hands in the time, so
// tests drive them with made-up times.
#pragma once

#include <string>
#include <vector>

namespace gd {

// Hands out script ticks as real time passes while an animation (or a wait) runs, and says how
// long the loop may sleep before the next frame is due. Frames are due on the tick grid, not a
// full tick after each draw: a frame that took 10 ms of a 16.7 ms tick waits 6.7 ms, not 16.7.
// Ticks are counted to the nearest boundary, so a frame that comes a little early (a vsync'd swap
// returning just before a boundary) still gets its tick and a 60 Hz display shows every refresh.
class FrameClock {
 public:
  // max_gap: a longer stall (a dragged window, a busy machine) is cut to this, so an animation
  // does not jump ahead.
  FrameClock(double ticks_per_second, double max_gap_seconds);

  // Ticks due at `now`. The first call after construction or stop() starts the clock at `now`
  // and returns 0.
  long long take(double now);
  void stop() { running_ = false; }
  bool running() const { return running_; }
  // Seconds from `now` until the next tick is due (0 if it already is). Only while running.
  double until_next(double now) const;

 private:
  double rate_;
  long long max_gap_ticks_;
  bool running_ = false;
  double origin_ = 0.0;      // time of tick 0
  long long delivered_ = 0;  // ticks handed out since origin_
};

// Counts the frames presented during one animation and the gaps between them, for
// GIMBAL_FRAME_STATS=1 (the viewer prints each run when its animation ends).
class FrameStats {
 public:
  void presented(double now);  // after each swap while animating; the first starts a run
  // Ends the run: "frames 180 in 2.98 s: 60.2 per second, gaps ms median 16.6 max 17.9" (the
  // rate counts the gaps between presented frames, (frames - 1) / (last - first)); "" when fewer
  // than two frames were presented.
  std::string finish();

 private:
  int frames_ = 0;
  double first_ = 0.0, last_ = 0.0;
  std::vector<double> gaps_;
};

}  // namespace gd
