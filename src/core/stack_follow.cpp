#include "core/stack_follow.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "core/rate_map.h"

namespace gd {

glm::dvec3 capped_rates(const EulerOrder& order, const EulerAngles& deg, const glm::dvec3& w,
                        double cap, double* share) {
  const std::array<glm::dvec3, 3> u = gimbal_axes<double>(order, deg);
  const glm::dvec3 lost = glm::normalize(glm::cross(u[0], u[1]));
  const double along = glm::dot(w, lost);
  // The plane part: w - along lost = (w.u0) u0 + (w.u1) u1, since u0 and u1 are orthonormal.
  const glm::dvec3 plane(glm::dot(w, u[0]), glm::dot(w, u[1]), 0.0);
  // Within the locked band (lock_info's kLockedDegrees) none of the lost part is done: there the
  // rest of a turn moves the middle gimbal off lock by rounding alone, and a share growing with
  // the reach would let that grow into a swing out of lock that depends on the rounding.
  const bool locked = lock_reach(order, deg) <= std::sin(deg_to_rad(kLockedDegrees));
  const auto map = locked ? std::nullopt : rate_map(order, deg);
  double t = 0.0;
  glm::dvec3 extra(0.0);
  if (map) {
    extra = *map * (along * lost);
    // Largest t in [0, 1] with |plane_i + t extra_i| <= limit for every gimbal. t = 0 always
    // fits: |plane_i| <= |w| <= limit for cap >= 1.
    const double limit = cap * glm::length(w);
    t = 1.0;
    for (int i = 0; i < 3; ++i) {
      if (std::fabs(plane[i] + extra[i]) <= limit) continue;
      const double bound = extra[i] > 0.0 ? limit - plane[i] : -limit - plane[i];
      t = std::min(t, std::max(0.0, bound / extra[i]));
    }
  }
  if (share) *share = t;
  return plane + t * extra;
}

StackFollow follow_body_turn(const EulerOrder& order, const EulerAngles& deg,
                             const glm::dvec3& axis, double degrees, Frame frame, double cap) {
  StackFollow out;
  out.angles = deg;
  // The body angular velocity at some angles: the axis in the world, or carried by the body.
  const auto velocity = [&](const EulerAngles& a) {
    return frame == Frame::Global ? axis : euler_matrix<double>(order, a) * axis;
  };
  const auto rates = [&](const EulerAngles& a) {
    double share = 1.0;
    const glm::dvec3 r = capped_rates(order, a, velocity(a), cap, &share);
    out.least_share = std::min(out.least_share, share);
    out.max_gain = std::max({out.max_gain, std::fabs(r.x), std::fabs(r.y), std::fabs(r.z)});
    return r;
  };
  // Runge-Kutta 4 in the hand's turn; each step turns no gimbal by much more than
  // kFollowStepDegrees (near lock the gimbals turn many times faster than the hand).
  const double total = deg_to_rad(degrees), sign = degrees < 0.0 ? -1.0 : 1.0;
  const double max_step = deg_to_rad(kFollowStepDegrees);
  double done = 0.0;
  while (std::fabs(total - done) > 0.0) {
    const glm::dvec3 k1 = rates(out.angles);
    const double gain = std::max({1.0, std::fabs(k1.x), std::fabs(k1.y), std::fabs(k1.z)});
    const double h = sign * std::min(std::fabs(total - done), max_step / gain);
    const EulerAngles a = out.angles;
    const glm::dvec3 k2 = rates(a + glm::degrees(k1 * (0.5 * h)));
    const glm::dvec3 k3 = rates(a + glm::degrees(k2 * (0.5 * h)));
    const glm::dvec3 k4 = rates(a + glm::degrees(k3 * h));
    out.angles = a + glm::degrees((k1 + 2.0 * k2 + 2.0 * k3 + k4) * (h / 6.0));
    done = std::fabs(total - done) <= std::fabs(h) ? total : done + h;
  }
  const glm::dquat q0 = euler_quat<double>(order, deg);
  const glm::dquat turn = glm::angleAxis(total, axis);
  const glm::dquat asked = frame == Frame::Global ? turn * q0 : q0 * turn;
  // The angle of asked^-1 q: 2 atan2(|vector part|, |w|), precise for small angles too.
  const glm::dquat d = glm::conjugate(asked) * euler_quat<double>(order, out.angles);
  out.missed_deg =
      rad_to_deg(2.0 * std::atan2(glm::length(glm::dvec3(d.x, d.y, d.z)), std::fabs(d.w)));
  return out;
}

}  // namespace gd
