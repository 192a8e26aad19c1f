// Every set of Euler angles that gives one orientation, for any of the 12 orders.
//
// Away from lock an orientation has exactly two solutions [outer, middle, inner] (outer and
// inner in (-180, 180]): matrix_to_euler's, and
//   Tait-Bryan:   (a + 180, 180 - b, c + 180)  (b > 0)  or  (a + 180, -180 - b, c + 180)  (b < 0)
//   proper Euler: (a + 180, -b, c + 180)
// At exact lock (matrix_at_lock: the reach read from the matrix is at most kExactLock) the outer
// and inner axes coincide and only their sum or their difference is defined: one solution is
// given, matrix_to_euler's (inner 0), with the combination that is still defined.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/euler.h"

namespace gd {

// At lock: outer + inner is defined when the outer and inner axes point the same way (the two
// turns add), outer - inner when they point opposite ways.
struct LockedCombination {
  bool sum = true;
  double degrees = 0.0;  // the value of outer + inner (or outer - inner), in (-180, 180]
};

struct EulerSolutions {
  std::vector<EulerAngles> angles;        // degrees; 2 away from exact lock, 1 at it
  std::optional<LockedCombination> lock;  // set exactly at exact lock
};

// Precondition: r is a rotation to double precision (from a normalised dquat or
// euler_matrix<double>). A float matrix passed in carries rounding of about 1e-7, which near
// lock shows up as a second solution splitting the turn by noise; pass the quaternion instead.
EulerSolutions euler_solutions(const EulerOrder& order, const glm::dmat3& r);
// Normalises q in double first. Precondition: q is not zero.
EulerSolutions euler_solutions(const EulerOrder& order, const glm::dquat& q);

// In words, e.g. "outer Y + inner Z = 50.0 deg: at lock only the sum is defined".
std::string describe_lock(const EulerOrder& order, const LockedCombination& lock);

}  // namespace gd
