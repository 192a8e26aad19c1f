#include "core/rate_map.h"

#include "core/singular_values.h"

namespace gd {

std::optional<glm::dmat3> rate_map(const EulerOrder& order, const EulerAngles& deg) {
  if (lock_reach(order, deg) <= kExactLock) return std::nullopt;
  const std::array<glm::dvec3, 3> u = gimbal_axes<double>(order, deg);
  return glm::inverse(glm::dmat3(u[0], u[1], u[2]));
}

double rate_gain(const glm::dmat3& map) { return singular_values(map)[0]; }

}  // namespace gd
