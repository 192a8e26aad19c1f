#include <gtest/gtest.h>

#include "core/axis.h"
#include "core/user_orientation.h"
#include "test_util.h"

namespace gd {
namespace {

TEST(UserOrientation, RotationsPass) {
  const RotationCheck id = check_rotation(glm::dmat3(1.0));
  EXPECT_TRUE(id.ok());
  EXPECT_EQ(id.det, 1.0);
  EXPECT_EQ(id.orthogonality, 0.0);
  // Example 3.1's Ry, typed row by row.
  const glm::dmat3 ry = matrix_from_rows({0, 0, -1, 0, 1, 0, 1, 0, 0});
  EXPECT_EQ(ry, axis_rotation<double>(Axis::Y, -90));
  EXPECT_TRUE(check_rotation(ry).ok());
  // Typed to four decimals: within 1e-3.
  const glm::dmat3 typed = matrix_from_rows({0.7071, -0.7071, 0, 0.7071, 0.7071, 0, 0, 0, 1});
  const RotationCheck t = check_rotation(typed);
  EXPECT_TRUE(t.ok()) << t.problem;
  EXPECT_NEAR(t.det, 0.99998, 1e-5);
}

TEST(UserOrientation, WhatIsWrongWithTheMeasuredValues) {
  const RotationCheck twice = check_rotation(glm::dmat3(2.0));
  EXPECT_FALSE(twice.ok());
  EXPECT_EQ(twice.det, 8.0);
  EXPECT_NEAR(twice.orthogonality, std::sqrt(27.0), 1e-15);  // 2^2 - 1 = 3 on each diagonal
  EXPECT_EQ(twice.problem,
            "not a rotation: det R = 8, not 1 within 0.001; ||R^T R - I|| = 5.19615, not 0 "
            "within 0.001 (rows not orthonormal)");
  const RotationCheck mirror = check_rotation(matrix_from_rows({1, 0, 0, 0, 1, 0, 0, 0, -1}));
  EXPECT_EQ(mirror.orthogonality, 0.0);
  EXPECT_EQ(mirror.problem, "not a rotation: det R = -1, not 1 within 0.001 (a reflection)");
  // A shear keeps det 1 but not orthogonality: sqrt(2 (0.01)^2 + (0.01)^4) = 0.0141425.
  const RotationCheck shear = check_rotation(matrix_from_rows({1, 0.01, 0, 0, 1, 0, 0, 0, 1}));
  EXPECT_EQ(shear.det, 1.0);
  EXPECT_EQ(shear.problem,
            "not a rotation: ||R^T R - I|| = 0.0141425, not 0 within 0.001 (rows not orthonormal)");
  const RotationCheck nan =
      check_rotation(matrix_from_rows({1, 0, 0, 0, 1, std::nan(""), 0, 0, 1}));
  EXPECT_EQ(nan.problem, "not a rotation: entry R12 is not a finite number");
  // Uniform scale: 1.0002 passes (det 1.0006, error 6.9e-4), 1.0004 does not (det 1.0012).
  EXPECT_TRUE(check_rotation(glm::dmat3(1.0002)).ok());
  EXPECT_FALSE(check_rotation(glm::dmat3(1.0004)).ok());
}

TEST(UserOrientation, QuaternionInput) {
  const auto unit = quat_from_user(0, 0, 1, 0);
  ASSERT_TRUE(unit);
  EXPECT_EQ(*unit.value, glm::dquat(0, 0, 1, 0));
  EXPECT_TRUE(unit.note.empty());
  const auto twice = quat_from_user(2, 0, 0, 0);
  ASSERT_TRUE(twice);
  EXPECT_EQ(*twice.value, glm::dquat(1, 0, 0, 0));
  EXPECT_EQ(twice.note, "normalised: |q| was 2, a rotation needs 1");
  const auto typed = quat_from_user(0.7071, 0.7071, 0, 0);
  ASSERT_TRUE(typed);
  EXPECT_NEAR(typed.value->w, std::sqrt(0.5), 1e-15);
  EXPECT_EQ(typed.note, "normalised: |q| was 0.99999, a rotation needs 1");
  const auto tiny = quat_from_user(1e-300, 0, 0, 1e-300);  // no underflow
  ASSERT_TRUE(tiny);
  EXPECT_NEAR(tiny.value->z, std::sqrt(0.5), 1e-15);
  const auto zero = quat_from_user(0, 0, 0, 0);
  EXPECT_FALSE(zero);
  EXPECT_EQ(zero.error, "the zero quaternion is not a rotation");
  const auto nan = quat_from_user(1, std::nan(""), 0, 0);
  EXPECT_FALSE(nan);
  EXPECT_EQ(nan.error, "component x is not a finite number");
  EXPECT_FALSE(quat_from_user(INFINITY, 0, 0, 0));
}

}  // namespace
}  // namespace gd
