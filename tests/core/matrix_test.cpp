#include <gtest/gtest.h>

#include <cstdio>

#include <glm/gtc/quaternion.hpp>

#include "core/matrix_model.h"

namespace gd {
namespace {

void drive(MatrixModel& m, int steps) {
  for (int i = 0; i < steps; ++i) {
    const Axis a = static_cast<Axis>(i % 3);
    m.rotate(a, 0.37, (i / 3) % 2 ? Frame::Local : Frame::Global);
  }
}

TEST(Matrix, DriftsWithoutReorthonormalisationAndNotWithIt) {
  MatrixModel plain, cured;
  cured.set_orthonormalise(true);
  drive(plain, 1'000'000);
  drive(cured, 1'000'000);
  std::printf(
      "[ figures  ] 1e6 float steps: ||R^T R - I|| without %.3g (det %.7f), with "
      "re-orthonormalisation %.3g (det %.7f)\n",
      plain.orthonormality_error(), plain.det(), cured.orthonormality_error(), cured.det());
  EXPECT_GT(plain.orthonormality_error(), 1e-4f);
  EXPECT_LT(cured.orthonormality_error(), 1e-6f);
  EXPECT_GT(plain.orthonormality_error(), 100.0f * cured.orthonormality_error());
  EXPECT_NEAR(cured.det(), 1.0f, 1e-6f);
}

TEST(Matrix, ExaggerationShowsDriftInAFewHundredSteps) {
  MatrixModel m;
  m.set_exaggerate_bits(8);
  drive(m, 600);
  std::printf("[ figures  ] 600 steps at 8 mantissa bits: ||R^T R - I|| %.3g, det %.4f\n",
              m.orthonormality_error(), m.det());
  EXPECT_GT(m.orthonormality_error(), 0.02f);
  m.set_orthonormalise(true);
  m.rotate(Axis::X, 0.0, Frame::Global);       // the cure snaps it back
  EXPECT_LT(m.orthonormality_error(), 1e-2f);  // entries are still rounded to 8 bits
}

TEST(Matrix, OrthonormaliseKeepsNoseAndGivesRotation) {
  glm::mat3 skewed(1.0f);
  skewed[0] = glm::vec3(1.05f, 0.02f, 0.01f);
  skewed[1] = glm::vec3(0.03f, 0.97f, -0.02f);
  skewed[2] = glm::vec3(0.01f, 0.04f, 1.1f);
  const glm::mat3 r = orthonormalise(skewed);
  EXPECT_LT(orthonormality_error(r), 1e-6f);
  EXPECT_NEAR(glm::determinant(r), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(r[2], glm::normalize(skewed[2])), 0.0f, 1e-6f);
}

TEST(Matrix, RoundMantissa) {
  EXPECT_EQ(round_mantissa(1.0f, 8), 1.0f);
  EXPECT_EQ(round_mantissa(0.0f, 8), 0.0f);
  EXPECT_FLOAT_EQ(round_mantissa(1.0f + 1.0f / 1024, 8), 1.0f);  // below 8-bit resolution
  EXPECT_FLOAT_EQ(round_mantissa(1.0f + 1.0f / 64, 8), 1.0f + 1.0f / 64);
  EXPECT_EQ(round_mantissa(0.3f, 0), 0.3f);  // off
}

}  // namespace
}  // namespace gd

namespace gd {
namespace {

// The polar factor: a rotation stays itself; a rotation scaled by 1.13 or skewed gives back an
// orthogonal matrix of det 1, and for the scaled one exactly the rotation it came from.
TEST(Matrix, NearestRotationIsThePolarFactor) {
  // Built in double: a float rotation is orthogonal only to float precision.
  const glm::dmat3 r = glm::mat3_cast(
      glm::angleAxis(glm::radians(114.0), glm::normalize(glm::dvec3(0.3, 1.0, -0.2))));
  const glm::dmat3 same = nearest_rotation(r), scaled = nearest_rotation(1.13 * r);
  glm::dmat3 skew(1.0);
  skew[2][1] = 0.25;  // z's column leans towards y
  const glm::dmat3 skewed = nearest_rotation(r * skew);
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(same[c][k], r[c][k], 1e-12);
      EXPECT_NEAR(scaled[c][k], r[c][k], 1e-12);
    }
  EXPECT_LT(orthonormality_error(skewed), 1e-12);
  EXPECT_NEAR(glm::determinant(skewed), 1.0, 1e-12);
  EXPECT_TRUE(is_rotation(glm::mat3(r)));
  EXPECT_FALSE(is_rotation(glm::mat3(1.13 * r)));   // det 1.44
  EXPECT_FALSE(is_rotation(glm::mat3(r * skew)));   // det 1, but not orthogonal
  EXPECT_TRUE(is_rotation(glm::mat3(1.0002 * r)));  // within the 1e-3 tolerance
}

}  // namespace
}  // namespace gd
