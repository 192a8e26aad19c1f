#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/angles.h"
#include "core/stack_follow.h"
#include "test_util.h"

namespace gd {
namespace {

// Angle between two rotations, degrees: computed here from the matrices' trace.
double angle_between(const glm::dmat3& a, const glm::dmat3& b) {
  const glm::dmat3 d = glm::transpose(a) * b;
  return rad_to_deg(std::acos(std::clamp((d[0][0] + d[1][1] + d[2][2] - 1.0) / 2.0, -1.0, 1.0)));
}

TEST(StackFollow, AwayFromLockTheStackEndsWhereTheQuaternionDoes) {
  // Random starts at least 30 degrees from lock, random axes, turns up to 40 degrees, both frames:
  // wherever the cap never bit, the stack's orientation is the quaternion product's within 1e-3.
  std::mt19937 rng(10);
  std::uniform_real_distribution<double> angle(-180.0, 180.0), turn(-40.0, 40.0);
  std::normal_distribution<double> n(0.0, 1.0);
  double worst = 0.0;
  int cases = 0;
  for (const EulerOrder& o : all_orders()) {
    for (int k = 0; k < 40; ++k) {
      const EulerAngles a{angle(rng), angle(rng), angle(rng)};
      if (lock_reach(o, a) < 0.5) continue;
      const glm::dvec3 axis = glm::normalize(glm::dvec3(n(rng), n(rng), n(rng)));
      const double d = turn(rng);
      for (Frame f : {Frame::Global, Frame::Local}) {
        const StackFollow s = follow_body_turn(o, a, axis, d, f);
        if (s.least_share < 1.0) continue;  // the path came near lock; tested below
        const glm::dquat q0 = euler_quat<double>(o, a);
        const glm::dquat dq = glm::angleAxis(deg_to_rad(d), axis);
        const glm::dquat want = f == Frame::Global ? dq * q0 : q0 * dq;
        const double e = angle_between(glm::mat3_cast(want), euler_matrix<double>(o, s.angles));
        worst = std::max(worst, e);
        EXPECT_LT(e, 1e-3) << o.name() << " " << k;
        EXPECT_NEAR(s.missed_deg, e, 1e-5);  // the trace's acos is good to about 1e-6
        EXPECT_LE(s.max_gain, kFollowRateCap);
        ++cases;
      }
    }
  }
  std::printf("[ figures  ] stack follows the arcball away from lock, %d cases: worst %.3g deg\n",
              cases, worst);
  EXPECT_GT(cases, 500);
}

TEST(StackFollow, AtLockTheTurnAboutTheLostDirectionIsNotDone) {
  // YXZ at pitch 90: the lost direction is u_outer x u_middle. Asked to turn about it, the stack
  // does not move; asked to turn about the middle axis, it does all of it.
  const EulerOrder o = default_order();
  const EulerAngles a{20.0, 90.0, 0.0};
  const LockInfo info = lock_info(o, a);
  ASSERT_TRUE(info.locked);
  const std::array<glm::dvec3, 3> u = gimbal_axes<double>(o, a);
  const glm::dvec3 lost = glm::normalize(glm::cross(u[0], u[1]));  // info.lost, in double
  EXPECT_NEAR(glm::length(lost - glm::dvec3(info.lost)), 0.0, 1e-6);
  const StackFollow refused = follow_body_turn(o, a, lost, 30.0, Frame::Global);
  EXPECT_EQ(refused.least_share, 0.0);
  EXPECT_NEAR(angle_between(euler_matrix<double>(o, a), euler_matrix<double>(o, refused.angles)),
              0.0, 1e-9);
  EXPECT_NEAR(refused.missed_deg, 30.0, 1e-9);
  EXPECT_LT(refused.max_gain, 1e-12);  // no gimbal moved

  const glm::dvec3 middle = u[1];
  const StackFollow done = follow_body_turn(o, a, middle, -30.0, Frame::Global);
  EXPECT_LT(done.missed_deg, 1e-3);
  EXPECT_NEAR(done.angles[1], 60.0, 1e-3);
  EXPECT_EQ(done.least_share, 0.0);  // the first step, at lock, had none of it to do
}

TEST(StackFollow, NearLockTheRatesAreCappedAndOnlyThatShareOfTheLostPartIsDone) {
  // At pitch 89 the turn about the lost direction needs 1/cos 89 = 57.3 degrees of inner gimbal
  // per degree; capped at 10, a share of 10 cos 89 = 0.175 of it is done in the first step.
  const EulerOrder o = default_order();
  const EulerAngles a{0.0, 89.0, 0.0};
  const glm::dvec3 lost(lock_info(o, a).lost);
  double share = 1.0;
  const glm::dvec3 r = capped_rates(o, a, lost, kFollowRateCap, &share);
  EXPECT_NEAR(share, kFollowRateCap * std::cos(deg_to_rad(89.0)), 1e-12);
  EXPECT_NEAR(std::max({std::fabs(r.x), std::fabs(r.y), std::fabs(r.z)}), kFollowRateCap, 1e-12);
  const StackFollow s = follow_body_turn(o, a, lost, 10.0, Frame::Global);
  EXPECT_LE(s.max_gain, kFollowRateCap + 1e-12);
  EXPECT_LT(s.least_share, 0.2);
  // The outer gimbal, turning at the cap, swings the lost direction away from the (world-fixed)
  // axis, so later steps do more of it; still degrees of the turn are refused.
  EXPECT_GT(s.missed_deg, 1.0);
  // Uncapped (a cap far above 57.3) the same turn is done.
  const StackFollow free = follow_body_turn(o, a, lost, 10.0, Frame::Global, 1e9);
  EXPECT_LT(free.missed_deg, 1e-3);
}

TEST(StackFollow, InsideTheLockedBandALongTurnAboutTheLostDirectionStaysRefused) {
  // Rounding moves the middle gimbal off lock by about 1e-7; the refusal must not depend on it:
  // turns of any length about the lost direction, seen through float axes, are all refused.
  const EulerOrder o = default_order();
  for (double b : {90.0, 90.3, 89.7}) {
    const EulerAngles a{0.0, b, 0.0};
    const glm::dvec3 lost(lock_info(o, a).lost);  // float, as the app has it
    for (double d = 10.0; d <= 90.0; d += 10.0) {
      const StackFollow s = follow_body_turn(o, a, lost, d, Frame::Global);
      EXPECT_NEAR(s.missed_deg, d, 0.01) << b << " " << d;
      EXPECT_NEAR(s.angles[1], b, 0.01) << b << " " << d;
    }
  }
}

TEST(StackFollow, TheCapBitesWithinItsStatedDistanceOfLock) {
  // 1/cos b = 10 at b = 84.26 degrees: just outside, the lost-direction turn is done in full;
  // just inside, it is not.
  const EulerOrder o = default_order();
  const double edge = rad_to_deg(std::acos(1.0 / kFollowRateCap));
  EXPECT_NEAR(90.0 - edge, 5.74, 5e-3);
  for (double b : {edge - 0.01, edge + 0.01}) {
    const EulerAngles a{0.0, b, 0.0};
    double share = 0.0;
    capped_rates(o, a, glm::dvec3(lock_info(o, a).lost), kFollowRateCap, &share);
    if (b < edge) EXPECT_EQ(share, 1.0) << b;
    else EXPECT_LT(share, 1.0) << b;
  }
}

}  // namespace
}  // namespace gd
