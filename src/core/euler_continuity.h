// Euler angles that change continuously along a path of orientations, for a stack that is
// re-solved from the orientation every frame.
#pragma once

#include "core/euler.h"
#include "core/euler_solutions.h"

namespace gd {

// Of the solutions, and of the +-360 degree turns of each angle, the one nearest `previous`
// (least sum of squared differences). At exact lock, where only outer + inner (or
// outer - inner) is defined, the split of it nearest the previous split. The result is not
// wrapped into (-180, 180]: each angle lies within 180 degrees of its previous value, so a path
// sampled finely enough (steps small against the rates, rate_map.h) has no jumps.
EulerAngles nearest_euler(const EulerSolutions& solutions, const EulerAngles& previous);
// The same, solving r first. Precondition as euler_solutions.
EulerAngles nearest_euler(const EulerOrder& order, const glm::dmat3& r,
                          const EulerAngles& previous);

}  // namespace gd
