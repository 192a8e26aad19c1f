#include "app/state/plot_history.h"

#include <algorithm>
#include <cmath>

#include "app/state/motion.h"

namespace gd {

namespace {

// The sample of the state at `tick`; it joins `prev` when that is an earlier tick's.
PlotSample sample_of(const DemoState& s, const PlotSample* prev, long long tick) {
  PlotSample x;
  x.tick = tick;
  x.q_stack = euler_quat<double>(s.order, s.angles);
  x.q_body = s.mode == Mode::Euler ? x.q_stack : glm::normalize(glm::dquat(s.orientation_quat()));
  if (s.mode == Mode::Euler || s.mode == Mode::Split) {
    x.angles = s.angles;
  } else {
    // Read back continuously: of the two solutions, the one the angles were moving along.
    const EulerAngles previous = prev ? prev->angles : s.display_angles();
    x.angles = resolved_angles(s.order, x.q_body, previous);
  }
  x.near = lock_info(s.order, x.angles).near;
  if (prev && prev->tick < tick) {
    const double dt = static_cast<double>(tick - prev->tick) / kTicksPerSecond;
    for (int k = 0; k < 3; ++k)
      x.rates[k] = std::remainder(x.angles[k] - prev->angles[k], 360.0) / dt;
    x.speed_stack = angle_between_deg(prev->q_stack, x.q_stack) / dt;
    x.speed_body = angle_between_deg(prev->q_body, x.q_body) / dt;
    x.joined = true;
  }
  return x;
}

// Whether two samples show the same state (whatever their ticks).
bool same_state(const PlotSample& a, const PlotSample& b) {
  constexpr double kSame = 1e-9;  // degrees: far below a pixel of any chart
  for (int k = 0; k < 3; ++k)
    if (std::fabs(std::remainder(a.angles[k] - b.angles[k], 360.0)) > kSame) return false;
  return angle_between_deg(a.q_stack, b.q_stack) <= kSame &&
         angle_between_deg(a.q_body, b.q_body) <= kSame;
}

void push(PlotHistory& h, const PlotSample& x) {
  h.samples.push_back(x);
  // Keep one sample at or before the chart's left edge, where its lines start.
  while (h.samples.size() >= 2 && h.samples[1].tick <= h.now - kPlotTicks) h.samples.pop_front();
}

const PlotSample* last(const PlotHistory& h) {
  return h.samples.empty() ? nullptr : &h.samples.back();
}

}  // namespace

void tick_history(DemoState& s) {
  PlotHistory& h = s.history;
  ++h.now;
  push(h, sample_of(s, last(h), h.now));
}

void pass_time(DemoState& s, long long ticks) {
  if (ticks <= 0) return;
  note_jump(s);
  PlotHistory& h = s.history;
  if (h.samples.empty()) push(h, sample_of(s, nullptr, h.now));
  PlotSample still = h.samples.back();
  still.rates = glm::dvec3(0.0);
  still.speed_stack = still.speed_body = 0.0;
  still.joined = true;
  // Only the last kPlotTicks can show: the earlier ticks of a long wait just pass.
  const long long shown = std::min(ticks, kPlotTicks + 1);
  h.now += ticks - shown;
  for (long long k = 0; k < shown; ++k) {
    still.tick = ++h.now;
    push(h, still);
  }
}

void note_jump(DemoState& s) {
  PlotHistory& h = s.history;
  const PlotSample* back = last(h);
  // At the same tick as `back`, so it does not join it.
  const PlotSample x = sample_of(s, back, h.now);
  if (back && same_state(x, *back)) return;
  push(h, x);
}

void clear_history(DemoState& s) { s.history = PlotHistory{}; }

}  // namespace gd
