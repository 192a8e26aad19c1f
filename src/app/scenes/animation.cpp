#include "app/scenes/animation.h"

#include <algorithm>
#include <cmath>

#include "app/state/drag.h"
#include "app/state/motion.h"
#include "app/state/plot_history.h"
#include "core/angles.h"
#include "core/axis_angle.h"
#include "core/double_cover.h"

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

// The quaternion and the matrix take q; q's sign stays continuous along the way.
void set_models(DemoState& s, const Animation& a, const glm::dquat& q) {
  const glm::quat qf(q);
  s.quat = a.quat0;
  s.quat.set(qf);
  s.matrix = a.matrix0;
  s.matrix.set(glm::mat3_cast(qf));
}

// The orientation at `f` of the interpolation's method. The last tick gives exactly the end's
// quaternion as `euler` would set it, with the sign the path arrives at.
glm::dquat interpolated(const DemoState& s, const Animation& a, double f, bool last) {
  const MotionPlan& p = a.plan;
  if (last && p.method != InterpMethod::Euler) return nearest_sign(glm::dquat(a.quat1), p.path.to);
  switch (p.method) {
    case InterpMethod::Slerp: return slerp(p.path, f);
    case InterpMethod::Nlerp: return nlerp(p.path, f);
    case InterpMethod::Euler: break;
  }
  const glm::dquat q = euler_quat<double>(s.order, euler_lerp(p.lerp_from, a.angles1, f));
  return nearest_sign(q, glm::dquat(s.quat.q()));
}

void tick_interpolation(DemoState& s, const Animation& a, double f, bool last) {
  const glm::dquat q = interpolated(s, a, f, last);
  set_models(s, a, q);
  if (a.plan.resolve_stack) s.angles = resolved_angles(s.order, q, s.angles);
  else s.angles = euler_lerp(a.angles0, a.angles1, f);
}

void tick_spin(DemoState& s, const Animation& a, double f) {
  const glm::dquat dq = *axis_angle_quat(a.plan.axis, a.degrees * f).value;
  const glm::quat dqf(dq);
  s.quat = a.quat0;
  s.quat.rotate(dqf, a.frame);
  s.matrix = a.matrix0;
  s.matrix.rotate(glm::mat3_cast(dqf), a.frame);
  if (!a.plan.resolve_stack) return;
  const glm::dquat q0 = euler_quat<double>(s.order, a.angles0);
  s.angles = resolved_angles(s.order, a.frame == Frame::Global ? dq * q0 : q0 * dq, s.angles);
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

namespace {

// Where an interpolation starts: the stack's orientation in euler mode, else the quaternion's.
glm::dquat interpolation_start(const DemoState& s) {
  if (s.mode == Mode::Euler) return euler_quat<double>(s.order, s.angles);
  return glm::normalize(glm::dquat(s.quat.q()));
}

}  // namespace

std::string interpolation_problem(const DemoState& s, const EulerAngles& to, Way way) {
  if (quat_path(interpolation_start(s), euler_quat<double>(s.order, to), way)) return {};
  return "'interpolate': the start and the end are the same rotation, so there is no long way "
         "(it would be a full turn about no axis in particular)";
}

void start_interpolation(DemoState& s, const EulerAngles& to, double seconds,
                         std::optional<InterpMethod> method, Way way) {
  Animation a = begin(s, seconds);
  a.kind = Animation::Kind::Interpolate;
  a.angles1 = to;
  a.quat1 = euler_quat(s.order, to);
  MotionPlan& p = a.plan;
  p.method = method.value_or(s.mode == Mode::Euler ? InterpMethod::Euler : InterpMethod::Slerp);
  p.resolve_stack = s.mode == Mode::Euler && p.method != InterpMethod::Euler;
  p.way = way;
  const glm::dquat from = interpolation_start(s);
  p.path = quat_path(from, euler_quat<double>(s.order, to), way)
               .value_or(*quat_path(from, euler_quat<double>(s.order, to), Way::Short));
  p.lerp_from =
      s.mode == Mode::Euler ? s.angles : resolved_angles(s.order, from, s.display_angles());
  LastInterpolation& r = s.last_interpolation.emplace();
  r.method = p.method;
  if (p.method == InterpMethod::Euler) {
    r.angle_deg = euler_lerp_angle_deg(s.order, p.lerp_from, to);
  } else {
    r.way = way;
    r.angle_deg = path_angle_deg(p.path);
  }
  s.animation = a;
}

void start_spin(DemoState& s, const glm::dvec3& axis, double degrees, double seconds) {
  Animation a = begin(s, seconds);
  a.kind = Animation::Kind::Spin;
  a.degrees = degrees;
  a.plan.axis = axis;
  a.plan.resolve_stack = s.mode == Mode::Euler || s.mode == Mode::Split;
  s.animation = a;
}

void start_drag(DemoState& s, const glm::dvec2& from, const glm::dvec2& to, double seconds) {
  begin_drag(s, from);
  if (seconds <= 0.0) {
    drag_to(s, to);
    end_drag(s);
    return;
  }
  Animation a = begin(s, seconds);
  a.kind = Animation::Kind::Drag;
  a.drag_from = from;
  a.drag_to = to;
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
    case Animation::Kind::Spin: tick_spin(s, a, f); break;
    case Animation::Kind::Drag:
      drag_to(s, a.drag_from + f * (a.drag_to - a.drag_from));
      if (last) end_drag(s);
      break;
  }
  if (last) s.animation.reset();
  follow_quaternion(s);
  record_trail(s);
  tick_history(s);
}

void finish_animation(DemoState& s) {
  while (s.animation) advance_animation(s);
}

}  // namespace gd
