#include "core/axis_angle.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"

namespace gd {

namespace {

// Flips v so its first non-zero component is positive.
glm::dvec3 canonical_sign(const glm::dvec3& v) {
  for (int k = 0; k < 3; ++k) {
    if (v[k] != 0.0) return v[k] > 0.0 ? v : -v;
  }
  return v;
}

bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

AxisAngle axis_angle(const glm::dquat& q_in) {
  glm::dquat q = glm::normalize(q_in);
  if (q.w < 0.0) q = -q;  // q and -q are the same rotation; w >= 0 gives the angle in [0, 180]
  const glm::dvec3 v(q.x, q.y, q.z);
  const double s = glm::length(v);  // sin(t/2)
  AxisAngle out;
  if (s == 0.0) return out;  // the identity
  // atan2 keeps full precision at both ends, where acos(w) or asin(s) would not.
  out.degrees = rad_to_deg(2.0 * std::atan2(s, q.w));
  out.axis = q.w == 0.0 ? canonical_sign(v / s) : v / s;
  return out;
}

AxisAngle axis_angle(const glm::dmat3& r) { return axis_angle(glm::quat_cast(r)); }

Checked<glm::dquat> axis_angle_quat(const glm::dvec3& axis, double degrees) {
  if (!finite(axis))
    return checked_error<glm::dquat>("the axis has a component that is not a finite number");
  if (!std::isfinite(degrees)) return checked_error<glm::dquat>("the angle is not a finite number");
  // Scale by the largest component first so that tiny or huge axes normalise without underflow.
  const double big = std::max({std::fabs(axis.x), std::fabs(axis.y), std::fabs(axis.z)});
  if (big == 0.0)
    return checked_error<glm::dquat>("the axis (0, 0, 0) is zero: it gives no direction");
  const glm::dvec3 unit = glm::normalize(axis / big);
  const SinCos h = sincos_deg(degrees / 2.0);
  Checked<glm::dquat> c;
  c.value = glm::dquat(h.c, h.s * unit.x, h.s * unit.y, h.s * unit.z);
  return c;
}

}  // namespace gd
