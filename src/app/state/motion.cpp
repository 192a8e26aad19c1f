#include "app/state/motion.h"

#include <utility>

#include "core/angles.h"
#include "core/axis_angle.h"
#include "core/euler_continuity.h"

namespace gd {

namespace {
thread_local LongWorkCheck long_work_check;
constexpr std::uint64_t kProductsBetweenChecks = 65536;
inline void poll(std::uint64_t n) {
  if (n % kProductsBetweenChecks == kProductsBetweenChecks - 1 && long_work_check)
    long_work_check();
}
}  // namespace

LongWorkCheck set_long_work_check(LongWorkCheck check) {
  std::swap(check, long_work_check);
  return check;
}

void rotate_models(DemoState& s, Axis axis, double degrees, Frame frame, std::uint64_t times) {
  const glm::quat dq = axis_quat(axis, degrees);
  const glm::mat3 dr = axis_rotation(axis, degrees);
  for (std::uint64_t n = 0; n < times; ++n) {
    s.quat.rotate(dq, frame);
    s.matrix.rotate(dr, frame);
    poll(n);
  }
}

void rotate_models(DemoState& s, const glm::dvec3& axis, double degrees, Frame frame,
                   std::uint64_t times) {
  const glm::dquat q = *axis_angle_quat(axis, degrees).value;
  const glm::quat dq(static_cast<float>(q.w), static_cast<float>(q.x), static_cast<float>(q.y),
                     static_cast<float>(q.z));
  const glm::mat3 dr(glm::mat3_cast(q));
  for (std::uint64_t n = 0; n < times; ++n) {
    s.quat.rotate(dq, frame);
    s.matrix.rotate(dr, frame);
    poll(n);
  }
}

std::optional<Gimbal> gimbal_for_axis(const EulerOrder& order, Axis axis) {
  // Inner first: in a proper Euler order (XYX) the axis named twice turns the inner gimbal, the
  // one that carries the aircraft directly.
  for (int k = 2; k >= 0; --k)
    if (order.axes[k] == axis) return static_cast<Gimbal>(k);
  return std::nullopt;
}

NudgeTarget nudge_target(const DemoState& s, Axis axis) {
  NudgeTarget t;
  t.stack = s.mode == Mode::Euler || (s.mode == Mode::Split && !s.follow);
  if (t.stack) t.gimbal = gimbal_for_axis(s.order, axis);
  t.model = s.mode != Mode::Euler;
  return t;
}

std::string no_gimbal_note(const EulerOrder& o, Axis axis) {
  return std::string("order ") + o.name() + " has no " + axis_letter(axis) +
         " gimbal: nothing turns about " + axis_letter(axis);
}

namespace {

glm::vec3 nose(const glm::mat3& r) { return r * glm::vec3(0.0f, 0.0f, kNoseTip); }

void push_point(std::vector<glm::vec3>& trail, const glm::vec3& p) {
  if (!trail.empty() && glm::distance(trail.back(), p) < 1e-4f) return;
  if (trail.size() >= kMaxTrailPoints)
    trail.erase(trail.begin(), trail.begin() + kMaxTrailPoints / 4);
  trail.push_back(p);
}

}  // namespace

void multiply_z(DemoState& s, const Complex& w) {
  s.z_before = s.z;
  s.z_factor = w;
  s.z = complex_multiply(s.z, w);
}

void record_trail(DemoState& s) {
  if (!s.trail) return;
  push_point(s.trail_stack, nose(euler_matrix(s.order, s.angles)));
  push_point(s.trail_model,
             nose(s.mode == Mode::Matrix ? s.matrix.r() : glm::mat3_cast(s.quat.q())));
}

void clear_trails(DemoState& s) {
  s.trail_stack.clear();
  s.trail_model.clear();
}

void follow_quaternion(DemoState& s) {
  if (s.follow && s.mode == Mode::Split)
    s.angles = resolved_angles(s.order, glm::dquat(s.quat.q()), s.angles);
}

EulerAngles resolved_angles(const EulerOrder& order, const glm::dquat& q,
                            const EulerAngles& previous) {
  const EulerAngles a = nearest_euler(euler_solutions(order, q), previous);
  return {wrap_deg(a[0]), wrap_deg(a[1]), wrap_deg(a[2])};
}

}  // namespace gd
