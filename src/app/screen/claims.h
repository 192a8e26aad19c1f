// Sentences on screen that state something about the numbers shown. Each claim is chosen here,
// in one function, from the numbers it talks about, with its tolerance named beside it, so that
// a test can sweep states and compare the words with the numbers (tests/app/claims_test.cpp).
#pragma once

#include <optional>
#include <string>

#include <glm/gtc/quaternion.hpp>

#include "core/euler.h"

namespace gd {

// q v's real part counts as 0 when its size is at most this. The panel prints three decimals,
// so any w it could show as non-zero is far above it; float rounding of a unit q (1e-7 an entry)
// times a vector of a few units stays below it.
constexpr double kPureTolerance = 1e-6;

// The vector panel's note under q v: "w != 0: not a vector" or, when |w| <= kPureTolerance,
// "w = 0: q v is a pure quaternion here: v is perpendicular to the axis, or q = +-1". The real
// part of q v is -(q's vector part . v): it is 0 exactly when one of those two holds.
std::string qv_note(const glm::dquat& qv);
bool qv_is_pure(const glm::dquat& qv);

// The sentence under the lock bar, chosen by core/euler.h's bands: within kLockedDegrees of the
// lock angle "LOCKED: outer Y and inner Z are parallel; no gimbal turns about (x, y, z)", within
// kNearLockDegrees "near lock: outer Y and inner Z almost parallel; weakest turn about (...)",
// and nothing further away. The direction is LockInfo::lost, the one the yellow arrow's head
// shows. `compact` leaves the direction out.
std::optional<std::string> lock_claim(const EulerOrder& order, const EulerAngles& deg,
                                      bool compact);

// Whether the rate map exists here (core/rate_map.h: not at exact lock). When it does not, the
// HUD says "gain: none at lock" instead of a number.
std::optional<std::string> no_gain_claim(const EulerOrder& order, const EulerAngles& deg,
                                         bool compact);

// The complex product's angles adding, as the HUD writes it: "arg 90.0 + 45.0 = 135.0". arg z is
// kept in (-180, 180], so where the sum leaves that range the sentence gives the sum and then
// the angle it is: "arg 135.0 + 90.0 = 225.0, i.e. -135.0" (never a false "= -135.0").
std::string angles_add_claim(double before_deg, double factor_deg, double after_deg);

// A rotation of less than this many degrees counts as none: the stage draws no axis for it, and
// the HUD names none. The HUD prints the angle with one decimal, so below this it would print
// 0.0 (or 0.1) beside an axis the rotation does not have.
constexpr double kNoRotationDegrees = 0.05;

// The HUD's axis-angle line: "axis (0.63, 0.55, 0.55) 115.7°", or for less than
// kNoRotationDegrees "no rotation: no axis (0.0°)" (the identity turns about every axis alike).
std::string axis_angle_claim(const glm::dvec3& axis, double degrees);

// "(0.00, 0.00, -1.00)": how a direction is printed in these sentences.
std::string direction_text(const glm::vec3& v);

}  // namespace gd
