// Slide 5 and example 6.1: q v q^-1 in the lecture's steps, in double.
#include <gtest/gtest.h>

#include <random>

#include "core/axis.h"
#include "core/axis_angle.h"
#include "core/quaternion_math.h"
#include "test_util.h"

namespace gd {
namespace {

void expect_quat(const glm::dquat& q, double w, double x, double y, double z, double tol) {
  EXPECT_NEAR(q.w, w, tol);
  EXPECT_NEAR(q.x, x, tol);
  EXPECT_NEAR(q.y, y, tol);
  EXPECT_NEAR(q.z, z, tol);
}

TEST(Sandwich, Example61StepByStep) {
  const double c = std::cos(glm::radians(45.0)), s = std::sin(glm::radians(45.0));
  const glm::dquat q = axis_quat<double>(Axis::X, 90);
  expect_quat(q, c, s, 0, 0, 1e-16);  // the half-angle form: (cos 45, sin 45, 0, 0)
  const SandwichSteps st = sandwich_steps(q, {1, 1, 1});
  expect_quat(st.q, c, s, 0, 0, 0.0);
  expect_quat(st.pure, 0, 1, 1, 1, 0.0);
  // q v = (w -0.7071, x 0.7071, y 0, z 1.4142): real part -sin 45 (x . v) = -0.7071, not pure.
  expect_quat(st.qv, -s, c, 0, c + s, 1e-15);
  EXPECT_NEAR(st.qv.w, -0.7071, 5e-5);
  EXPECT_NEAR(st.qv.x, 0.7071, 5e-5);
  EXPECT_NEAR(st.qv.z, 1.4142, 5e-5);
  expect_quat(st.q_inverse, c, -s, 0, 0, 1e-15);
  expect_quat(st.result, 0, 1, -1, 1, 1e-15);  // (q v) q^-1 = (0, v'): pure again
  EXPECT_NEAR(st.rotated.x, 1, 1e-15);
  EXPECT_NEAR(st.rotated.y, -1, 1e-15);
  EXPECT_NEAR(st.rotated.z, 1, 1e-15);
  // GLM's operator q * vec3 gives the same vector.
  const glm::dvec3 g = q * glm::dvec3(1, 1, 1);
  EXPECT_NEAR(glm::distance(g, st.rotated), 0.0, 1e-15);
}

TEST(Sandwich, StepsHoldForRandomRotationsAndVectors) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int n = 0; n < 1000; ++n) {
    const glm::dquat q = test::random_dquat(rng);
    const glm::dvec3 v(u(rng), u(rng), u(rng));
    const SandwichSteps st = sandwich_steps(q, v);
    const AxisAngle aa = axis_angle(q);
    const double half = glm::radians(aa.degrees) / 2.0;
    // Real part of q v: -sin(t/2) (axis . v), with q's sign (w >= 0 in axis_angle).
    const double sign = q.w >= 0 ? 1.0 : -1.0;
    EXPECT_NEAR(st.qv.w, -sign * std::sin(half) * glm::dot(aa.axis, v), 1e-12);
    EXPECT_NEAR(st.result.w, 0.0, 1e-12);
    EXPECT_NEAR(glm::distance(st.rotated, q * v), 0.0, 1e-12);
    EXPECT_NEAR(glm::distance(st.rotated, glm::mat3_cast(q) * v), 0.0, 1e-12);
    EXPECT_NEAR(glm::distance(rotate_by_sandwich(q, v), st.rotated), 0.0, 1e-15);
    EXPECT_NEAR(glm::length(st.rotated), glm::length(v), 1e-12);  // a rotation keeps length
  }
}

TEST(Sandwich, DoubleFormulasMatchGlm) {
  std::mt19937 rng(13);
  for (int n = 0; n < 1000; ++n) {
    const glm::dquat a = test::random_dquat(rng), b = test::random_dquat(rng);
    EXPECT_NEAR(glm::length(hamilton_product(a, b) - a * b), 0.0, 1e-15);
    const glm::dquat g = glm::inverse(2.0 * a);
    EXPECT_NEAR(glm::length(lecture_inverse(2.0 * a) - g), 0.0, 1e-15);
  }
}

}  // namespace
}  // namespace gd
