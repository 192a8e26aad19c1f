#include <gtest/gtest.h>

#include <random>

#include "core/double_cover.h"
#include "core/euler.h"
#include "test_util.h"

namespace gd {
namespace {

TEST(DoubleCover, QAndMinusQGiveTheSameMatrix) {
  std::mt19937 rng(10);
  for (int n = 0; n < 1000; ++n) {
    const glm::dquat q = test::random_dquat(rng);
    const glm::dquat m = negated(q);
    EXPECT_EQ(m.w, -q.w);
    EXPECT_EQ(m.x, -q.x);
    EXPECT_EQ(m.y, -q.y);
    EXPECT_EQ(m.z, -q.z);
    EXPECT_GT(glm::length(m - q), 1.0);  // far apart on the sphere (2 |q| = 2)...
    EXPECT_LT(test::max_diff(glm::mat3_cast(m), glm::mat3_cast(q)), 1e-15);  // ...one rotation
    const glm::quat f(q);
    EXPECT_EQ(glm::mat3_cast(negated(f)), glm::mat3_cast(f));  // float too, exactly
  }
}

TEST(DoubleCover, NearestSignPicksTheHemisphereOfThePrevious) {
  const glm::dquat prev(0.6, 0.8, 0.0, 0.0);
  const glm::dquat q(-0.5, -0.5, 0.5, 0.5);  // dot with prev = -0.7
  EXPECT_EQ(nearest_sign(q, prev), -q);
  EXPECT_EQ(nearest_sign(-q, prev), -q);
  EXPECT_EQ(nearest_sign(glm::dquat(0, 0, 1, 0), prev), glm::dquat(0, 0, 1, 0));  // tie: q
  const glm::quat qf(q), pf(prev);
  EXPECT_EQ(nearest_sign(qf, pf), -qf);
}

TEST(DoubleCover, SignStaysContinuousWhenSetFromMatrices) {
  // A body spun twice round about a tilted axis; its quaternion read back from the matrix each
  // step (glm::quat_cast picks a sign per matrix) jumps to -q somewhere. Kept nearest the
  // previous one, it moves in small steps throughout.
  const glm::dvec3 axis = glm::normalize(glm::dvec3(1.0, 2.0, 3.0));
  glm::dquat prev_raw(1, 0, 0, 0), prev(1, 0, 0, 0);
  double raw_jump = 0.0, kept_jump = 0.0;
  for (int n = 1; n <= 7200; ++n) {
    const glm::dmat3 r = test::rotation(axis, glm::radians(0.1 * n));
    const glm::dquat raw = glm::quat_cast(r);
    const glm::dquat kept = nearest_sign(raw, prev);
    raw_jump = std::max(raw_jump, glm::length(raw - prev_raw));
    kept_jump = std::max(kept_jump, glm::length(kept - prev));
    EXPECT_LT(test::max_diff(glm::mat3_cast(kept), r), 1e-12);
    prev_raw = raw;
    prev = kept;
  }
  EXPECT_GT(raw_jump, 1.0);
  EXPECT_LT(kept_jump, 0.002);  // 0.1 degree of turn moves q by 2 sin(0.025 deg) = 8.7e-4
  // After 720 degrees the kept q is back at +1: two turns go once round the sphere.
  EXPECT_NEAR(prev.w, 1.0, 1e-9);
}

}  // namespace
}  // namespace gd
