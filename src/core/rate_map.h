// How fast the gimbals must turn to give the body a chosen angular velocity.
//
// The gimbal rates map to the body's angular velocity (world frame) through the gimbal axes:
//   w = u_outer da + u_middle db + u_inner dc = J (da, db, dc),  J = [u_outer u_middle u_inner]
// (gimbal_axes). The rate map is J^-1: rates = J^-1 w. |det J| is lock_reach (|cos b|
// Tait-Bryan, |sin b| proper), so near lock some angular velocities need ever faster gimbals and
// at lock J^-1 does not exist.
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "core/euler.h"

namespace gd {

// The map from angular velocity (world frame, rad/s) to angle rates (rad/s) at the given angles
// (degrees): row r gives gimbal r's rate (outer, middle, inner); stored as every glm matrix,
// map[column][row]. None at exact lock (lock_reach <= kExactLock).
std::optional<glm::dmat3> rate_map(const EulerOrder& order, const EulerAngles& deg);

// The gain: the largest singular value of the map, i.e. the most angle rate a unit angular
// velocity can need. Since J's columns are unit and u_outer is perpendicular to u_middle, J's
// middle singular value is 1 and the gain depends on the reach only:
//   gain = 1 / sqrt(1 - sqrt(1 - reach^2)),  i.e. 1 / sqrt(1 - |sin b|) for Tait-Bryan orders.
double rate_gain(const glm::dmat3& map);

}  // namespace gd
