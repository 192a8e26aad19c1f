// The lecture's quaternion formulas (docs/lecture.md section 6), written out so the tests can check
// them against GLM's glm::quat. Layout everywhere: glm::quat(w, x, y, z).
#pragma once

#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace gd {

// (a)(b) component by component, as in the lecture.
glm::quat hamilton_product(const glm::quat& a, const glm::quat& b);

// q^-1 = (w, -x, -y, -z) / (w^2 + x^2 + y^2 + z^2).
glm::quat lecture_inverse(const glm::quat& q);

// v' = q (0, v) q^-1 for a unit q.
glm::vec3 rotate_by_sandwich(const glm::quat& q, const glm::vec3& v);

// "w=0.707 x=0.707 y=0 z=0": component names always printed, w first.
std::string format_quat(const glm::quat& q, int precision = 3);

}  // namespace gd
