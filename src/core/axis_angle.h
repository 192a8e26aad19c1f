// A rotation as a unit axis and an angle about it (right-handed), and the quaternion of one:
// q = (cos t/2, sin t/2 axis), the half-angle form (LECTURE.md section 6).
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/checked.h"

namespace gd {

struct AxisAngle {
  glm::dvec3 axis{1.0, 0.0, 0.0};  // unit length
  double degrees = 0.0;            // in [0, 180]
};

// The axis and angle of q; q and -q give the same answer (q is taken with w >= 0). At the
// identity: axis (1, 0, 0), angle 0. At exactly 180 degrees (w = 0), where axis and -axis are
// the same rotation, the axis is the one whose first non-zero component is positive.
// Precondition: q is not zero and has finite components (it is normalised here).
AxisAngle axis_angle(const glm::dquat& q);

// The same for a rotation matrix, through its quaternion (glm::quat_cast picks the largest
// component first, so it is stable at every angle, 180 degrees included).
// Precondition: r is a rotation (check_rotation in user_orientation.h for user input).
AxisAngle axis_angle(const glm::dmat3& r);

// The quaternion for a turn of `degrees` about `axis`; the axis is normalised first, and its
// length does not matter. Exact at multiples of 90 degrees of the half angle (sincos_deg).
// Errors: a zero axis (no direction), or a NaN or infinite component or angle.
Checked<glm::dquat> axis_angle_quat(const glm::dvec3& axis, double degrees);

}  // namespace gd
