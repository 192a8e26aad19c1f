#include "core/arcball.h"

#include <cmath>

namespace gd {

glm::dvec3 arcball_point(const glm::dvec2& disc) {
  const double r2 = glm::dot(disc, disc);
  if (r2 >= 1.0) {
    const glm::dvec2 rim = disc / std::sqrt(r2);
    return {rim.x, rim.y, 0.0};
  }
  return {disc.x, disc.y, std::sqrt(1.0 - r2)};
}

glm::dquat arcball_turn(const glm::dvec3& p0, const glm::dvec3& p1) {
  const glm::dvec3 sum = p0 + p1;
  // Opposite points: no bisector; |sum| is 2 cos(t/2), so below 1e-12 the arc is 180 degrees
  // to well within double rounding.
  if (glm::length(sum) < 1e-12) return {0.0, 0.0, 0.0, 1.0};
  const glm::dvec3 h = glm::normalize(sum);
  // (0, h) (0, p0)* = (0, h) (0, -p0) = (h.p0, p0 x h).
  const glm::dvec3 v = glm::cross(p0, h);
  return glm::normalize(glm::dquat(glm::dot(h, p0), v.x, v.y, v.z));
}

}  // namespace gd
