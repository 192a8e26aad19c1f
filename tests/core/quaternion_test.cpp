#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "core/axis.h"
#include "core/quaternion_math.h"
#include "core/quaternion_model.h"

namespace gd {
namespace {

glm::quat random_quat(std::mt19937& rng) {
  std::normal_distribution<float> n(0, 1);
  return glm::normalize(glm::quat(n(rng), n(rng), n(rng), n(rng)));
}

TEST(Quaternion, LectureProductEqualsGlm) {
  std::mt19937 rng(1);
  for (int i = 0; i < 1000; ++i) {
    const glm::quat a = random_quat(rng), b = random_quat(rng);
    const glm::quat g = a * b, l = hamilton_product(a, b);
    EXPECT_NEAR(g.w, l.w, 1e-6);
    EXPECT_NEAR(g.x, l.x, 1e-6);
    EXPECT_NEAR(g.y, l.y, 1e-6);
    EXPECT_NEAR(g.z, l.z, 1e-6);
  }
}

TEST(Quaternion, AssociativeNotCommutative) {
  std::mt19937 rng(2);
  int noncommuting = 0;
  for (int i = 0; i < 1000; ++i) {
    const glm::quat a = random_quat(rng), b = random_quat(rng), c = random_quat(rng);
    const glm::quat l = hamilton_product(hamilton_product(a, b), c);
    const glm::quat r = hamilton_product(a, hamilton_product(b, c));
    EXPECT_NEAR(glm::length(l - r), 0.0f, 1e-5f);
    noncommuting += glm::length(hamilton_product(a, b) - hamilton_product(b, a)) > 1e-3f;
  }
  EXPECT_GT(noncommuting, 990);  // random pairs essentially never commute
}

TEST(Quaternion, SandwichEqualsMatrixRotation) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-2, 2);
  for (int i = 0; i < 1000; ++i) {
    const glm::quat q = random_quat(rng);
    const glm::vec3 v(u(rng), u(rng), u(rng));
    const glm::vec3 a = rotate_by_sandwich(q, v);
    const glm::vec3 b = glm::mat3_cast(q) * v;
    EXPECT_NEAR(glm::distance(a, b), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::distance(a, q * v), 0.0f, 1e-5f);
  }
}

TEST(Quaternion, AxisQuatMatchesAxisMatrix) {
  for (Axis a : {Axis::X, Axis::Y, Axis::Z}) {
    for (double deg : {-170.0, -90.0, -1.0, 0.0, 0.5, 33.0, 90.0, 180.0, 270.0}) {
      const glm::mat3 m = glm::mat3_cast(axis_quat(a, deg));
      const glm::mat3 r = axis_rotation(a, deg);
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(m[c][k], r[c][k], 1e-6) << axis_letter(a) << deg;
    }
  }
}

TEST(Quaternion, GlobalAndLocalMultiplyOnOppositeSides) {
  QuaternionModel g, l;
  const glm::quat start = axis_quat(Axis::Y, 40);
  g.set(start);
  l.set(start);
  g.rotate(Axis::X, 30, Frame::Global);
  l.rotate(Axis::X, 30, Frame::Local);
  const glm::quat dq = axis_quat(Axis::X, 30);
  EXPECT_NEAR(glm::length(g.q() - dq * start), 0, 1e-6);
  EXPECT_NEAR(glm::length(l.q() - start * dq), 0, 1e-6);
  EXPECT_GT(glm::length(g.q() - l.q()), 0.05f);
}

TEST(Quaternion, RenormalisationKeepsUnitLengthOverAMillionSteps) {
  QuaternionModel on, off;
  off.set_renormalise(false);
  float worst_on = 0.0f;
  for (int i = 0; i < 1'000'000; ++i) {
    // A mix of axes and frames so the rounding does not cancel.
    const Axis a = static_cast<Axis>(i % 3);
    const Frame f = (i / 3) % 2 ? Frame::Local : Frame::Global;
    on.rotate(a, 0.37, f);
    off.rotate(a, 0.37, f);
    worst_on = std::max(worst_on, std::fabs(on.length() - 1.0f));
  }
  std::printf(
      "[ figures  ] 1e6 steps: worst | |q|-1 | with renormalisation %.3g (%llu "
      "renormalisations), final without %.3g\n",
      worst_on, static_cast<unsigned long long>(on.renormalisations()),
      std::fabs(off.length() - 1.0f));
  EXPECT_LT(worst_on, 1e-6f);
  EXPECT_GT(on.renormalisations(), 0u);
  EXPECT_EQ(off.renormalisations(), 0u);
  EXPECT_GT(std::fabs(off.length() - 1.0f), 1e-5f);  // without it the length drifts
}

TEST(Quaternion, RenormalisesOnlyOutsideTheBand) {
  QuaternionModel m;
  m.set(glm::quat(1.0000001f, 0, 0, 0));
  m.rotate(Axis::X, 0.0, Frame::Global);
  EXPECT_EQ(m.renormalisations(), 0u);
  m.set(glm::quat(1.01f, 0, 0, 0));
  m.rotate(Axis::X, 0.0, Frame::Global);
  EXPECT_EQ(m.renormalisations(), 1u);
  EXPECT_NEAR(m.length(), 1.0f, 1e-7f);
}

}  // namespace
}  // namespace gd
