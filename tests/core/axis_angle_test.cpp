#include <gtest/gtest.h>

#include <random>

#include "core/axis.h"
#include "core/axis_angle.h"
#include "test_util.h"

namespace gd {
namespace {

void expect_axis_angle(const AxisAngle& got, const glm::dvec3& axis, double degrees,
                       double tol = 1e-12) {
  EXPECT_NEAR(got.axis.x, axis.x, tol);
  EXPECT_NEAR(got.axis.y, axis.y, tol);
  EXPECT_NEAR(got.axis.z, axis.z, tol);
  EXPECT_NEAR(got.degrees, degrees, tol);
}

TEST(AxisAngle, IdentityAndHalfTurns) {
  expect_axis_angle(axis_angle(glm::dquat(1, 0, 0, 0)), {1, 0, 0}, 0.0, 0.0);
  expect_axis_angle(axis_angle(glm::dquat(-1, 0, 0, 0)), {1, 0, 0}, 0.0, 0.0);
  expect_axis_angle(axis_angle(glm::dmat3(1.0)), {1, 0, 0}, 0.0, 0.0);
  // 180 degrees about -y is 180 about +y: the axis with its first non-zero component positive.
  expect_axis_angle(axis_angle(glm::dquat(0, 0, -1, 0)), {0, 1, 0}, 180.0, 0.0);
  expect_axis_angle(axis_angle(glm::dquat(0, 0, 1, 0)), {0, 1, 0}, 180.0, 0.0);
  expect_axis_angle(axis_angle(axis_rotation<double>(Axis::Y, 180)), {0, 1, 0}, 180.0, 0.0);
  const glm::dvec3 d = glm::normalize(glm::dvec3(-1, 2, -2));
  expect_axis_angle(axis_angle(glm::dquat(0, d.x, d.y, d.z)), -d, 180.0);
  expect_axis_angle(axis_angle(glm::mat3_cast(glm::dquat(0, d.x, d.y, d.z))), -d, 180.0);
}

TEST(AxisAngle, HalfAngleForm) {
  // 90 degrees about x: (cos 45, sin 45, 0, 0). The axis is normalised first.
  const auto q = axis_angle_quat({1, 0, 0}, 90);
  ASSERT_TRUE(q);
  EXPECT_NEAR(q.value->w, std::cos(glm::radians(45.0)), 1e-16);
  EXPECT_NEAR(q.value->x, std::sin(glm::radians(45.0)), 1e-16);
  EXPECT_EQ(q.value->y, 0.0);
  EXPECT_EQ(q.value->z, 0.0);
  const auto z = axis_angle_quat({0, 0, 5}, 180);
  ASSERT_TRUE(z);
  EXPECT_EQ(*z.value, glm::dquat(0, 0, 0, 1));  // exact at quarter turns of the half angle
  const auto tiny = axis_angle_quat({0, 1e-300, 0}, 60);
  ASSERT_TRUE(tiny);
  EXPECT_NEAR(tiny.value->y, 0.5, 1e-15);
}

TEST(AxisAngle, BadAxesAreErrors) {
  const auto zero = axis_angle_quat({0, 0, 0}, 30);
  EXPECT_FALSE(zero);
  EXPECT_EQ(zero.error, "the axis (0, 0, 0) is zero: it gives no direction");
  EXPECT_FALSE(axis_angle_quat({std::nan(""), 0, 1}, 30));
  EXPECT_FALSE(axis_angle_quat({0, INFINITY, 1}, 30));
  const auto bad_angle = axis_angle_quat({0, 0, 1}, std::nan(""));
  EXPECT_FALSE(bad_angle);
  EXPECT_EQ(bad_angle.error, "the angle is not a finite number");
}

TEST(AxisAngle, RoundTripsForRandomAxesAndAngles) {
  std::mt19937 rng(14);
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<double> angle(-360.0, 360.0);
  for (int k = 0; k < 2000; ++k) {
    const glm::dvec3 axis = glm::normalize(glm::dvec3(n(rng), n(rng), n(rng)));
    const double deg = angle(rng);
    const glm::dquat q = *axis_angle_quat(axis, deg).value;
    EXPECT_LT(test::max_diff(glm::mat3_cast(q), test::rotation(axis, glm::radians(deg))), 1e-14);
    // The answer is in [0, 180]: a turn of t about a is |t| wrapped, about +-a.
    const double w = std::remainder(deg, 360.0);
    const glm::dvec3 want_axis = w >= 0 ? axis : -axis;
    for (const AxisAngle& got : {axis_angle(q), axis_angle(-q), axis_angle(glm::mat3_cast(q))}) {
      expect_axis_angle(got, want_axis, std::fabs(w), 1e-9);
    }
  }
  // Small angles keep their precision (atan2, not acos).
  const AxisAngle small = axis_angle(axis_quat<double>(Axis::Z, 1e-6));
  EXPECT_NEAR(small.degrees, 1e-6, 1e-20);
}

}  // namespace
}  // namespace gd
