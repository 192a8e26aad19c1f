#include "app/screen/claims.h"

#include <cmath>
#include <cstdio>

#include "core/rate_map.h"

namespace gd {

namespace {

std::string fixed2(double v) {
  if (std::fabs(v) < 5e-3) v = 0.0;  // no "-0.00"
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string outer_and_inner(const EulerOrder& o) {
  return std::string("outer ") + axis_letter(o.axes[0]) + " and inner " + axis_letter(o.axes[2]);
}

}  // namespace

std::string axis_angle_claim(const glm::dvec3& axis, double degrees) {
  char deg[32];
  std::snprintf(deg, sizeof deg, "%.1f\xc2\xb0", degrees);
  if (degrees < kNoRotationDegrees) return std::string("no rotation: no axis (") + deg + ")";
  return "axis " + direction_text(glm::vec3(axis)) + " " + deg;
}

std::string direction_text(const glm::vec3& v) {
  return "(" + fixed2(v.x) + ", " + fixed2(v.y) + ", " + fixed2(v.z) + ")";
}

bool qv_is_pure(const glm::dquat& qv) { return std::fabs(qv.w) <= kPureTolerance; }

std::string qv_note(const glm::dquat& qv) {
  if (qv_is_pure(qv))
    return "w = 0: q v is a pure quaternion here: v is perpendicular to the axis, or q = +-1";
  return "w != 0: not a vector";
}

std::optional<std::string> lock_claim(const EulerOrder& order, const EulerAngles& deg,
                                      bool compact) {
  const LockInfo lock = lock_info(order, deg);
  if (!lock.near) return std::nullopt;
  const std::string axes = outer_and_inner(order);
  if (lock.locked)
    return "LOCKED: " + axes + " are parallel" +
           (compact ? "" : "; no gimbal turns about " + direction_text(lock.lost));
  return "near lock: " + axes + " almost parallel" +
         (compact ? "" : "; weakest turn about " + direction_text(lock.lost));
}

std::string angles_add_claim(double before_deg, double factor_deg, double after_deg) {
  const auto deg1 = [](double v) {
    if (std::fabs(v) < 0.05) v = 0.0;  // no "-0.0"
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return std::string(buf);
  };
  const double sum = before_deg + factor_deg;
  const std::string head = "arg " + deg1(before_deg) + " + " + deg1(factor_deg) + " = ";
  // The written sum and the written angle agree to the printed tenth: one number will do.
  if (deg1(sum) == deg1(after_deg)) return head + deg1(after_deg);
  return head + deg1(sum) + ", i.e. " + deg1(after_deg);
}

std::optional<std::string> no_gain_claim(const EulerOrder& order, const EulerAngles& deg,
                                         bool compact) {
  if (rate_map(order, deg)) return std::nullopt;
  return std::string(compact ? "gain: none at lock"
                             : "gain: none at lock, no rates reach every turn");
}

}  // namespace gd
