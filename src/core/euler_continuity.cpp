#include "core/euler_continuity.h"

#include <cmath>
#include <limits>

namespace gd {

namespace {

// angle + k 360 nearest `near`.
double nearest_turn(double angle, double near) {
  return angle + 360.0 * std::round((near - angle) / 360.0);
}

double distance2(const EulerAngles& a, const EulerAngles& b) {
  const glm::dvec3 d = a - b;
  return glm::dot(d, d);
}

// Split the locked combination so (outer, inner) move least: with outer + inner = S fixed (mod
// 360) the nearest point to (po, pi) moves both by half of S - (po + pi), taken mod 360 to be
// smallest; for outer - inner the inner moves the other way.
EulerAngles split_at_lock(const EulerAngles& solution, const LockedCombination& lock,
                          const EulerAngles& previous) {
  const double po = previous[0], pi = previous[2];
  const double d = std::remainder(lock.degrees - (lock.sum ? po + pi : po - pi), 360.0);
  return {po + 0.5 * d, nearest_turn(solution[1], previous[1]),
          lock.sum ? pi + 0.5 * d : pi - 0.5 * d};
}

}  // namespace

EulerAngles nearest_euler(const EulerSolutions& solutions, const EulerAngles& previous) {
  if (solutions.lock) return split_at_lock(solutions.angles.front(), *solutions.lock, previous);
  EulerAngles best{0.0};
  double best_d = std::numeric_limits<double>::infinity();
  for (const EulerAngles& s : solutions.angles) {
    const EulerAngles near{nearest_turn(s[0], previous[0]), nearest_turn(s[1], previous[1]),
                           nearest_turn(s[2], previous[2])};
    const double d = distance2(near, previous);
    if (d < best_d) {
      best_d = d;
      best = near;
    }
  }
  return best;
}

EulerAngles nearest_euler(const EulerOrder& order, const glm::dmat3& r,
                          const EulerAngles& previous) {
  return nearest_euler(euler_solutions(order, r), previous);
}

}  // namespace gd
