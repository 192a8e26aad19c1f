// Helpers shared by the core tests: random orientations and matrix differences in double.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace gd::test {

// Uniform over the rotations: a normalised 4D Gaussian.
inline glm::dquat random_dquat(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return glm::normalize(glm::dquat(n(rng), n(rng), n(rng), n(rng)));
}

inline double max_diff(const glm::dmat3& a, const glm::dmat3& b) {
  double m = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m = std::max(m, std::fabs(a[c][r] - b[c][r]));
  return m;
}

// Rotation about a unit axis by an angle in radians (world frame: R <- rot R).
inline glm::dmat3 rotation(const glm::dvec3& unit_axis, double radians) {
  return glm::mat3_cast(glm::angleAxis(radians, unit_axis));
}

}  // namespace gd::test
