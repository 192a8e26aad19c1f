#include "viewer/frame_clock.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gd {

FrameClock::FrameClock(double ticks_per_second, double max_gap_seconds)
    : rate_(ticks_per_second),
      max_gap_ticks_(std::max(1LL, std::llround(max_gap_seconds * ticks_per_second))) {}

long long FrameClock::take(double now) {
  if (!running_) {
    running_ = true;
    origin_ = now;
    delivered_ = 0;
    return 0;
  }
  long long due = static_cast<long long>(std::floor((now - origin_) * rate_ + 0.5));
  if (due - delivered_ > max_gap_ticks_) {
    due = delivered_ + max_gap_ticks_;
    origin_ = now - static_cast<double>(due) / rate_;  // carry on from here, not from the stall
  }
  const long long ticks = std::max(0LL, due - delivered_);
  delivered_ += ticks;
  return ticks;
}

double FrameClock::until_next(double now) const {
  // Tick k is due from half a tick before its boundary (take() rounds to the nearest).
  const double due = origin_ + (static_cast<double>(delivered_) + 0.5) / rate_;
  return std::max(0.0, due - now);
}

void FrameStats::presented(double now) {
  if (frames_ == 0) first_ = now;
  else gaps_.push_back(now - last_);
  last_ = now;
  ++frames_;
}

std::string FrameStats::finish() {
  std::string line;
  if (frames_ >= 2) {
    std::vector<double> g = gaps_;
    std::sort(g.begin(), g.end());
    const double span = last_ - first_;
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "frames %d in %.2f s: %.1f per second, gaps ms median %.1f max %.1f", frames_,
                  span, (frames_ - 1) / span, 1e3 * g[g.size() / 2], 1e3 * g.back());
    line = buf;
  }
  *this = FrameStats();
  return line;
}

}  // namespace gd
