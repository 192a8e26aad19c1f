// Ways from one orientation to another, as functions of t in [0, 1], with how far and how fast
// each one turns the body (for `interpolate` and the speed plot).
//
// Unit quaternions cover each rotation twice (q and -q), so between two orientations there are
// two great-circle paths: the short way, a turn of angle_between_deg, and the long way, through
// -b, a turn of 360 degrees minus that. slerp follows the path at constant angular speed; nlerp
// (the normalised straight chord) follows the same path, so it turns by the same total, but its
// speed is highest in the middle. The app's Euler lerp moves each angle linearly.
#pragma once

#include <optional>
#include <string_view>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/euler.h"

namespace gd {

enum class Way { Short, Long };

const char* way_name(Way w);                          // "short", "long"
std::optional<Way> parse_way(std::string_view name);  // exactly "short" or "long"

// The rotation angle between two orientations, in [0, 180]: the angle of a^-1 b.
// Precondition: a and b are unit quaternions.
double angle_between_deg(const glm::dquat& a, const glm::dquat& b);

// The path from `from` the chosen way: q(t) = from * (cos(t h), sin(t h) axis).
struct QuatPath {
  glm::dquat from;
  glm::dquat to;                   // b or -b: the end this way arrives at
  glm::dvec3 axis{1.0, 0.0, 0.0};  // unit, in from's body frame (any axis when h = 0)
  double half_angle = 0.0;         // h in radians, in [0, pi]: the body turns by 2h
};

// Preconditions: a and b are unit quaternions. None for the long way when a and b are the same
// rotation: it would be a full turn, about no axis in particular.
std::optional<QuatPath> quat_path(const glm::dquat& a, const glm::dquat& b, Way way);

// Total angle the body turns along the path, degrees: angle_between_deg for the short way,
// 360 minus it for the long way; slerp and nlerp alike.
double path_angle_deg(const QuatPath& p);

glm::dquat slerp(const QuatPath& p, double t);  // constant angular speed
glm::dquat nlerp(const QuatPath& p, double t);  // normalise((1 - t) from + t to)

// Angular speed of the body in degrees per unit of t (divide by the duration for deg/s).
double slerp_speed_deg(const QuatPath& p);  // constant: path_angle_deg
double nlerp_speed_deg(const QuatPath& p, double t);

// The app's Euler-angle lerp: each angle wrap_deg(from + (to - from) t), straight through the
// angles (not the shortest wrap of each).
EulerAngles euler_lerp(const EulerAngles& from, const EulerAngles& to, double t);
// |w| of the body while the angles lerp: |J (to - from)| with J = gimbal_axes at the angles of t.
double euler_lerp_speed_deg(const EulerOrder& order, const EulerAngles& from, const EulerAngles& to,
                            double t);
// Total angle turned: the integral of euler_lerp_speed_deg over t in [0, 1], by Simpson's rule
// on 512 intervals (against 65536 intervals: at most 4e-12 apart, relative, over 2,400 random
// lerps in all 12 orders).
double euler_lerp_angle_deg(const EulerOrder& order, const EulerAngles& from,
                            const EulerAngles& to);

}  // namespace gd
