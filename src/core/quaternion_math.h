// The lecture's quaternion formulas (docs/lecture.md section 6), written out so the tests can check
// them against GLM's glm::quat. Layout everywhere: glm::quat(w, x, y, z). Each formula is given
// in float (the models) and double (the numbers the app shows); one implementation serves both.
#pragma once

#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace gd {

// (a)(b) component by component, as in the lecture.
glm::quat hamilton_product(const glm::quat& a, const glm::quat& b);
glm::dquat hamilton_product(const glm::dquat& a, const glm::dquat& b);

// q^-1 = (w, -x, -y, -z) / (w^2 + x^2 + y^2 + z^2). Precondition: q is not zero.
glm::quat lecture_inverse(const glm::quat& q);
glm::dquat lecture_inverse(const glm::dquat& q);

// v' = q (0, v) q^-1. Precondition: q is a unit quaternion.
glm::vec3 rotate_by_sandwich(const glm::quat& q, const glm::vec3& v);
glm::dvec3 rotate_by_sandwich(const glm::dquat& q, const glm::dvec3& v);

// The sandwich product in the lecture's steps (slide 5, example 6.1), for a unit q.
struct SandwichSteps {
  glm::dquat q;          // the rotation
  glm::dquat pure;       // v as the pure quaternion (0, v)
  glm::dquat qv;         // the one-sided product q v: real part -sin(t/2) (axis . v), not pure
  glm::dquat q_inverse;  // q^-1
  glm::dquat result;     // (q v) q^-1 = (0, v'): pure again
  glm::dvec3 rotated;    // v', the vector part of result
};
SandwichSteps sandwich_steps(const glm::dquat& q, const glm::dvec3& v);

// "w=0.707 x=0.707 y=0 z=0": component names always printed, w first.
std::string format_quat(const glm::quat& q, int precision = 3);

}  // namespace gd
