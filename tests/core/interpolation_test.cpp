#include <gtest/gtest.h>

#include <random>

#include "core/angles.h"
#include "core/axis.h"
#include "core/interpolation.h"
#include "test_util.h"

namespace gd {
namespace {

using test::max_diff;

glm::dquat rz(double deg) { return axis_quat<double>(Axis::Z, deg); }

// Angle the body turns between t and t + dt, per unit t, from two samples.
template <typename F>
double sampled_speed(F&& path, double t, double dt = 1e-6) {
  return angle_between_deg(path(t), path(t + dt)) / dt;
}

// Sum of the angles between n + 1 samples: the total turned, measured without any speed formula.
// Exact for a path along one great circle (slerp, nlerp); short of a curved one by O(1 / n^2).
template <typename F>
double sampled_total(F&& path, int n = 1000) {
  double sum = 0.0;
  for (int k = 0; k < n; ++k)
    sum += angle_between_deg(path(double(k) / n), path(double(k + 1) / n));
  return sum;
}

TEST(Interpolation, AngleBetween) {
  EXPECT_NEAR(angle_between_deg(rz(30), rz(100)), 70.0, 1e-12);
  EXPECT_NEAR(angle_between_deg(rz(30), -rz(100)), 70.0, 1e-12);  // -q is the same rotation
  EXPECT_NEAR(angle_between_deg(rz(-90), rz(90)), 180.0, 1e-12);
  EXPECT_NEAR(angle_between_deg(rz(170), rz(-170)), 20.0, 1e-12);
  EXPECT_EQ(angle_between_deg(rz(40), rz(40)), 0.0);
}

TEST(Interpolation, ShortAndLongWayAboutOneAxis) {
  const glm::dquat a = rz(0), b = rz(90);
  const auto s = quat_path(a, b, Way::Short), l = quat_path(a, b, Way::Long);
  ASSERT_TRUE(s && l);
  EXPECT_NEAR(path_angle_deg(*s), 90.0, 1e-12);
  EXPECT_NEAR(path_angle_deg(*l), 270.0, 1e-12);  // 360 - 90
  // Short: half way is Rz(45). Long: the other way round, through -b: a third of the way is
  // Rz(-90), two thirds Rz(-180), and it ends at -b (the same rotation as b).
  EXPECT_LT(max_diff(glm::mat3_cast(slerp(*s, 0.5)), glm::mat3_cast(rz(45))), 1e-15);
  EXPECT_LT(max_diff(glm::mat3_cast(slerp(*l, 1.0 / 3.0)), glm::mat3_cast(rz(-90))), 1e-15);
  EXPECT_LT(max_diff(glm::mat3_cast(slerp(*l, 2.0 / 3.0)), glm::mat3_cast(rz(180))), 1e-15);
  const glm::dquat end = slerp(*l, 1.0);
  EXPECT_NEAR(glm::length(end - (-b)), 0.0, 1e-15);
  EXPECT_LT(max_diff(glm::mat3_cast(end), glm::mat3_cast(b)), 1e-15);
  // nlerp takes the same two ways: by symmetry its midpoints are slerp's.
  EXPECT_LT(max_diff(glm::mat3_cast(nlerp(*s, 0.5)), glm::mat3_cast(rz(45))), 1e-15);
  EXPECT_LT(max_diff(glm::mat3_cast(nlerp(*l, 0.5)), glm::mat3_cast(rz(-135))), 1e-15);
}

TEST(Interpolation, BothWaysForRandomPairs) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> t01(0.0, 1.0);
  for (int n = 0; n < 300; ++n) {
    const glm::dquat a = test::random_dquat(rng), b = test::random_dquat(rng);
    const double between = angle_between_deg(a, b);
    const auto s = quat_path(a, b, Way::Short), l = quat_path(a, b, Way::Long);
    ASSERT_TRUE(s && l);
    EXPECT_NEAR(path_angle_deg(*s), between, 1e-9);
    EXPECT_NEAR(path_angle_deg(*l), 360.0 - between, 1e-9);
    // The short way is GLM's slerp.
    const double t = t01(rng);
    EXPECT_LT(max_diff(glm::mat3_cast(slerp(*s, t)), glm::mat3_cast(glm::slerp(a, b, t))), 1e-9);
    for (const QuatPath& p : {*s, *l}) {
      const auto sl = [&](double u) { return slerp(p, u); };
      const auto nl = [&](double u) { return nlerp(p, u); };
      // Both end at b (as a rotation) and turn by the path's angle in total.
      EXPECT_LT(max_diff(glm::mat3_cast(sl(1.0)), glm::mat3_cast(b)), 1e-12);
      EXPECT_LT(max_diff(glm::mat3_cast(nl(1.0)), glm::mat3_cast(b)), 1e-12);
      EXPECT_NEAR(sampled_total(sl), path_angle_deg(p), 1e-6);
      EXPECT_NEAR(sampled_total(nl), path_angle_deg(p), 1e-6);
      // Speeds: slerp's is the constant, nlerp's matches its samples.
      EXPECT_NEAR(sampled_speed(sl, t), slerp_speed_deg(p), 1e-3);
      EXPECT_NEAR(sampled_speed(nl, t), nlerp_speed_deg(p, t), 1e-3 * nlerp_speed_deg(p, t) + 1e-3);
    }
  }
}

TEST(Interpolation, SlerpSpeedIsFlatNlerpIsNot) {
  const auto p = quat_path(rz(0), rz(150), Way::Short);
  ASSERT_TRUE(p);
  EXPECT_EQ(slerp_speed_deg(*p), path_angle_deg(*p));
  // nlerp on a 150 degree turn: the chord is short of the arc, so the speed peaks mid-way.
  // Analytically: speed(t) = 2 sin(h) / |c(t)|^2 rad, |c|^2 = 1 - 2 t (1 - t) (1 - cos h), h = 75.
  const double h = deg_to_rad(75.0);
  for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    const double c2 = 1.0 - 2.0 * t * (1.0 - t) * (1.0 - std::cos(h));
    EXPECT_NEAR(nlerp_speed_deg(*p, t), rad_to_deg(2.0 * std::sin(h) / c2), 1e-9) << t;
  }
  EXPECT_GT(nlerp_speed_deg(*p, 0.5) / nlerp_speed_deg(*p, 0.0), 1.5);
  // Sampled: slerp's steps are all the same size, nlerp's are not.
  const auto sl = [&](double u) { return slerp(*p, u); };
  EXPECT_NEAR(sampled_speed(sl, 0.05), sampled_speed(sl, 0.5), 1e-3);
}

TEST(Interpolation, LongWayNeedsTwoDifferentRotations) {
  const glm::dquat a = rz(40);
  EXPECT_FALSE(quat_path(a, a, Way::Long));
  EXPECT_FALSE(quat_path(a, -a, Way::Long));
  const auto s = quat_path(a, -a, Way::Short);
  ASSERT_TRUE(s);
  EXPECT_EQ(path_angle_deg(*s), 0.0);
  EXPECT_LT(max_diff(glm::mat3_cast(slerp(*s, 0.5)), glm::mat3_cast(a)), 1e-15);
  // A turn of a hair: the long way is almost a full turn.
  const auto l = quat_path(a, rz(40.001), Way::Long);
  ASSERT_TRUE(l);
  EXPECT_NEAR(path_angle_deg(*l), 359.999, 1e-9);
}

TEST(Interpolation, EulerLerpIsTheAppsFormula) {
  // Straight through the angles: 170 -> -170 goes 340 degrees back through 0, not 20 forward.
  const EulerOrder o = default_order();
  const EulerAngles from{170.0, 0.0, 0.0}, to{-170.0, 0.0, 0.0};
  EXPECT_NEAR(euler_lerp(from, to, 0.5)[0], 0.0, 1e-12);
  EXPECT_NEAR(euler_lerp(from, to, 0.25)[0], 85.0, 1e-12);
  EXPECT_NEAR(euler_lerp({10, 20, 30}, {50, -40, 90}, 0.5)[1], -10.0, 1e-12);
  // One gimbal moving: the speed is constant, and the total is the 340 degrees.
  EXPECT_NEAR(euler_lerp_speed_deg(o, from, to, 0.3), 340.0, 1e-9);
  EXPECT_NEAR(euler_lerp_angle_deg(o, from, to), 340.0, 1e-9);
}

TEST(Interpolation, EulerLerpSpeedVariesAndItsTotalIsMeasured) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> angle(-170.0, 170.0), middle(-80.0, 80.0);
  for (const EulerOrder& o : all_orders()) {
    for (int n = 0; n < 20; ++n) {
      const EulerAngles from{angle(rng), middle(rng), angle(rng)};
      const EulerAngles to{angle(rng), middle(rng), angle(rng)};
      const auto path = [&](double t) {
        return glm::normalize(euler_quat<double>(o, euler_lerp(from, to, t)));
      };
      const double total = euler_lerp_angle_deg(o, from, to);
      EXPECT_NEAR(sampled_total(path, 4000), total, 1e-5 * total) << o.name();
      // Never shorter than the direct turn (the short slerp is the shortest path).
      EXPECT_GE(total, angle_between_deg(path(0.0), path(1.0)) - 1e-9) << o.name();
      for (double t : {0.1, 0.5, 0.9}) {
        EXPECT_NEAR(sampled_speed(path, t), euler_lerp_speed_deg(o, from, to, t), 1e-4 * total)
            << o.name();
      }
    }
  }
  // Outer and inner at once: the speed is not constant, because the angle between their axes
  // changes with the middle one (u_outer . u_inner = -sin b for YXZ).
  const EulerOrder o = default_order();
  const EulerAngles from{0.0, 0.0, 0.0}, to{120.0, 80.0, 90.0};
  const double s0 = euler_lerp_speed_deg(o, from, to, 0.0),
               s1 = euler_lerp_speed_deg(o, from, to, 1.0);
  EXPECT_GT(std::fabs(s0 - s1), 10.0);
}

TEST(Interpolation, WayNames) {
  EXPECT_EQ(parse_way("short"), Way::Short);
  EXPECT_EQ(parse_way("long"), Way::Long);
  EXPECT_FALSE(parse_way("Long"));
  EXPECT_STREQ(way_name(Way::Long), "long");
}

}  // namespace
}  // namespace gd
