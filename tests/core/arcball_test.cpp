#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/arcball.h"
#include "core/frame.h"
#include "core/quaternion_math.h"
#include "core/quaternion_model.h"
#include "test_util.h"

namespace gd {
namespace {

// The same rotation: q or -q within tol, component by component.
::testing::AssertionResult same_rotation(const glm::dquat& a, const glm::dquat& b, double tol) {
  const double d = std::min(glm::length(glm::dvec4(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z)),
                            glm::length(glm::dvec4(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z)));
  if (d <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << format_quat(glm::quat(a), 6) << " vs " << format_quat(glm::quat(b), 6) << ": " << d;
}

TEST(Arcball, DiscPointsLieOnTheSphereFacingTheViewer) {
  EXPECT_EQ(arcball_point({0.0, 0.0}), glm::dvec3(0.0, 0.0, 1.0));
  const glm::dvec3 p = arcball_point({0.6, 0.0});
  EXPECT_NEAR(p.z, 0.8, 1e-15);
  // Outside the disc: the nearest rim point.
  const glm::dvec3 rim = arcball_point({3.0, -4.0});
  EXPECT_NEAR(rim.x, 0.6, 1e-15);
  EXPECT_NEAR(rim.y, -0.8, 1e-15);
  EXPECT_EQ(rim.z, 0.0);
}

TEST(Arcball, TurnIsTheArcAboutThePerpendicularAxis) {
  // Independent formula: axis p0 x p1 (normalised), angle acos(p0 . p1), through glm::angleAxis;
  // and the turn carries p0 onto p1 (the grabbed point stays under the cursor).
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> u(-1.3, 1.3);
  int cases = 0;
  for (int k = 0; k < 2000; ++k) {
    const glm::dvec3 p0 = arcball_point({u(rng), u(rng)});
    const glm::dvec3 p1 = arcball_point({u(rng), u(rng)});
    const glm::dvec3 c = glm::cross(p0, p1);
    if (glm::length(c) < 1e-6) continue;  // the axis formula needs two distinct directions
    const glm::dquat want =
        glm::angleAxis(std::acos(std::clamp(glm::dot(p0, p1), -1.0, 1.0)), glm::normalize(c));
    const glm::dquat dq = arcball_turn(p0, p1);
    EXPECT_TRUE(same_rotation(dq, want, 1e-9)) << k;
    EXPECT_NEAR(glm::length(dq * p0 - p1), 0.0, 1e-12) << k;
    ++cases;
  }
  EXPECT_GT(cases, 1900);
}

TEST(Arcball, AQuarterDragTurnsAQuarterNotHalf) {
  // From the centre of the disc to its right rim: 90 degrees about +y (z towards x), not 180 as
  // Shoemake's p1 p0* would give.
  const glm::dquat dq = arcball_turn(arcball_point({0.0, 0.0}), arcball_point({1.0, 0.0}));
  EXPECT_TRUE(same_rotation(dq, glm::angleAxis(glm::radians(90.0), glm::dvec3(0, 1, 0)), 1e-15));
  const glm::dvec3 p0(0, 0, 1), p1(1, 0, 0);
  const glm::dquat shoemake = glm::dquat(0.0, p1) * glm::conjugate(glm::dquat(0.0, p0));
  EXPECT_TRUE(same_rotation(dq * dq, shoemake, 1e-15));
}

TEST(Arcball, NoDragIsNoTurnAndOppositeRimPointsAreHalfATurnAboutTheViewAxis) {
  const glm::dvec3 p = arcball_point({0.3, -0.2});
  EXPECT_TRUE(same_rotation(arcball_turn(p, p), glm::dquat(1, 0, 0, 0), 1e-15));
  const glm::dvec3 a = arcball_point({-2.0, 0.0}), b = arcball_point({2.0, 0.0});
  const glm::dquat dq = arcball_turn(a, b);
  EXPECT_TRUE(same_rotation(dq, glm::dquat(0, 0, 0, 1), 1e-15));
  EXPECT_NEAR(glm::length(dq * a - b), 0.0, 1e-15);
}

TEST(Arcball, GlobalAppliesBeforeTheBodyLocalAfter) {
  // The same drag dq applied by QuaternionModel: global q <- dq q turns about the drag's axis in
  // the world; local q <- q dq about that axis carried by the body, i.e. about q axis q^-1.
  std::mt19937 rng(7);
  for (int k = 0; k < 200; ++k) {
    const glm::dquat q = test::random_dquat(rng);
    const glm::dquat dq = arcball_turn(arcball_point({0.1, 0.2}), arcball_point({0.7, -0.4}));
    QuaternionModel global, local;
    global.set(glm::quat(q));
    local.set(glm::quat(q));
    global.rotate(glm::quat(dq), Frame::Global);
    local.rotate(glm::quat(dq), Frame::Local);
    EXPECT_TRUE(same_rotation(glm::dquat(global.q()), dq * q, 1e-6));
    EXPECT_TRUE(same_rotation(glm::dquat(local.q()), q * dq, 1e-6));
    // Local is global about the body-carried axis: q dq = (q dq q^-1) q.
    const glm::dquat carried = q * dq * glm::inverse(q);
    EXPECT_TRUE(same_rotation(glm::dquat(local.q()), carried * q, 1e-6));
  }
  // And they differ unless the axis is the body's own: one explicit case.
  const glm::dquat q = glm::angleAxis(glm::radians(90.0), glm::dvec3(1, 0, 0));
  const glm::dquat dq = glm::angleAxis(glm::radians(90.0), glm::dvec3(0, 1, 0));
  EXPECT_FALSE(same_rotation(dq * q, q * dq, 1e-3));
}

}  // namespace
}  // namespace gd
