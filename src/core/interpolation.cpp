#include "core/interpolation.h"

#include <cmath>

#include "core/angles.h"

namespace gd {

const char* way_name(Way w) { return w == Way::Short ? "short" : "long"; }

std::optional<Way> parse_way(std::string_view name) {
  if (name == "short") return Way::Short;
  if (name == "long") return Way::Long;
  return std::nullopt;
}

namespace {

glm::dvec3 vector_part(const glm::dquat& q) { return {q.x, q.y, q.z}; }

}  // namespace

double angle_between_deg(const glm::dquat& a, const glm::dquat& b) {
  const glm::dquat r = glm::conjugate(a) * b;
  // atan2 rather than acos(|w|): exact near 0 and 180 degrees.
  return rad_to_deg(2.0 * std::atan2(glm::length(vector_part(r)), std::fabs(r.w)));
}

std::optional<QuatPath> quat_path(const glm::dquat& a, const glm::dquat& b, Way way) {
  QuatPath p;
  p.from = a;
  p.to = b;
  glm::dquat r = glm::conjugate(a) * b;  // the turn in a's body frame: a r = b
  // The short way ends at whichever of b and -b is nearer a (w >= 0); the long way at the other.
  const bool flip = way == Way::Short ? r.w < 0.0 : r.w >= 0.0;
  if (flip) {
    r = -r;
    p.to = -b;
  }
  const glm::dvec3 v = vector_part(r);
  const double s = glm::length(v);
  if (s == 0.0) {
    if (way == Way::Long) return std::nullopt;  // r = -1: a full turn about any axis
    return p;                                   // r = 1: no turn
  }
  p.axis = v / s;
  p.half_angle = std::atan2(s, r.w);
  return p;
}

double path_angle_deg(const QuatPath& p) { return rad_to_deg(2.0 * p.half_angle); }

glm::dquat slerp(const QuatPath& p, double t) {
  const double h = t * p.half_angle;
  const glm::dvec3 v = std::sin(h) * p.axis;
  return p.from * glm::dquat(std::cos(h), v.x, v.y, v.z);
}

glm::dquat nlerp(const QuatPath& p, double t) {
  return glm::normalize((1.0 - t) * p.from + t * p.to);
}

double slerp_speed_deg(const QuatPath& p) { return path_angle_deg(p); }

double nlerp_speed_deg(const QuatPath& p, double t) {
  // q = c / |c| with c = (1 - t) from + t to: dq/dt is the part of c' = to - from perpendicular to
  // q, over |c|; the body turns at twice the rate q moves on the unit sphere.
  const glm::dquat c = (1.0 - t) * p.from + t * p.to;
  const glm::dquat q = glm::normalize(c);
  const glm::dquat dc = p.to - p.from;
  const glm::dquat dq = (dc - glm::dot(q, dc) * q) / glm::length(c);
  return rad_to_deg(2.0 * glm::length(dq));
}

EulerAngles euler_lerp(const EulerAngles& from, const EulerAngles& to, double t) {
  EulerAngles out;
  for (int k = 0; k < 3; ++k) out[k] = wrap_deg(from[k] + (to[k] - from[k]) * t);
  return out;
}

double euler_lerp_speed_deg(const EulerOrder& order, const EulerAngles& from, const EulerAngles& to,
                            double t) {
  const std::array<glm::dvec3, 3> u = gimbal_axes<double>(order, from + (to - from) * t);
  const glm::dvec3 rates = to - from;  // degrees per unit t, constant
  return glm::length(u[0] * rates[0] + u[1] * rates[1] + u[2] * rates[2]);
}

double euler_lerp_angle_deg(const EulerOrder& order, const EulerAngles& from,
                            const EulerAngles& to) {
  constexpr int kIntervals = 512;  // even, for Simpson's rule
  double sum = 0.0;
  for (int n = 0; n <= kIntervals; ++n) {
    const double weight = (n == 0 || n == kIntervals) ? 1.0 : (n % 2 ? 4.0 : 2.0);
    sum += weight * euler_lerp_speed_deg(order, from, to, static_cast<double>(n) / kIntervals);
  }
  return sum / (3.0 * kIntervals);
}

}  // namespace gd
