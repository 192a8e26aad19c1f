#include "app/animation.h"

#include <algorithm>
#include <cmath>

#include "app/motion.h"
#include "core/angles.h"

namespace gd {

int ticks_for(double seconds) {
  return std::max(1, static_cast<int>(std::lround(seconds * kTicksPerSecond)));
}

namespace {

Animation begin(const DemoState& s, double seconds) {
  Animation a;
  a.ticks = ticks_for(seconds);
  a.frame = s.frame;
  a.angles0 = s.angles;
  a.quat0 = s.quat;
  a.matrix0 = s.matrix;
  return a;
}

void tick_sweep(DemoState& s, const Animation& a, double f) {
  if (a.gimbal) {
    const int k = static_cast<int>(*a.gimbal);
    s.angles[k] = wrap_deg(a.angles0[k] + a.degrees * f);
  }
  if (a.axis) {
    s.quat = a.quat0;
    s.matrix = a.matrix0;
    rotate_models(s, *a.axis, a.degrees * f, a.frame, 1);
  } else if (a.free_axis) {
    s.quat = a.quat0;
    s.matrix = a.matrix0;
    rotate_models(s, *a.free_axis, a.degrees * f, a.frame, 1);
  }
}

void tick_count(DemoState& s, const Animation& a) {
  const auto upto = [&](int t) { return a.count * static_cast<std::uint64_t>(t) / a.ticks; };
  const std::uint64_t n = upto(a.done) - upto(a.done - 1);
  if (a.free_axis) rotate_models(s, *a.free_axis, a.degrees, a.frame, n);
  else rotate_models(s, *a.axis, a.degrees, a.frame, n);
}

void tick_interpolation(DemoState& s, const Animation& a, double f, bool last) {
  for (int k = 0; k < 3; ++k)
    s.angles[k] = wrap_deg(a.angles0[k] + (a.angles1[k] - a.angles0[k]) * f);
  const glm::quat q = last ? a.quat1 : glm::slerp(a.quat0.q(), a.quat1, static_cast<float>(f));
  s.quat = a.quat0;
  s.quat.set(q);
  s.matrix = a.matrix0;
  s.matrix.set(glm::mat3_cast(q));
}

}  // namespace

void start_sweep(DemoState& s, const Command& inner, double seconds) {
  Animation a = begin(s, seconds);
  a.degrees = inner.degrees;
  const std::string_view name = inner.name();
  if (name == "rotate") {
    if (inner.any_axis) a.free_axis = inner.vec;
    else a.axis = inner.axis;
    if (inner.count > 1) {
      a.kind = Animation::Kind::Count;
      a.count = inner.count;
    }
  } else if (name == "turn") {
    a.gimbal = inner.gimbal;
  } else if (name == "cturn" || s.mode == Mode::Complex) {  // a nudge in complex mode turns z
    a.kind = Animation::Kind::ComplexTurn;
    a.z0 = s.z;
  } else {  // nudge
    const NudgeTarget t = nudge_target(s, inner.axis);
    a.gimbal = t.gimbal;
    if (t.stack && !t.gimbal) s.note = no_gimbal_note(s.order, inner.axis);
    if (t.model) a.axis = inner.axis;
  }
  s.animation = a;
}

void start_interpolation(DemoState& s, const EulerAngles& to, double seconds) {
  Animation a = begin(s, seconds);
  a.kind = Animation::Kind::Interpolate;
  a.angles1 = to;
  a.quat1 = euler_quat(s.order, to);
  s.animation = a;
}

void advance_animation(DemoState& s) {
  if (!s.animation) return;
  Animation& a = *s.animation;
  ++a.done;
  const bool last = a.done >= a.ticks;
  const double f = last ? 1.0 : a.fraction();
  switch (a.kind) {
    case Animation::Kind::Sweep: tick_sweep(s, a, f); break;
    case Animation::Kind::Count: tick_count(s, a); break;
    case Animation::Kind::Interpolate: tick_interpolation(s, a, f, last); break;
    case Animation::Kind::ComplexTurn:
      s.z = a.z0 * unit_complex(a.degrees * f);
      s.z_before = a.z0;
      s.z_factor = unit_complex(a.degrees * f);
      break;
  }
  if (last) s.animation.reset();
  follow_quaternion(s);
  record_trail(s);
}

void finish_animation(DemoState& s) {
  while (s.animation) advance_animation(s);
}

}  // namespace gd
