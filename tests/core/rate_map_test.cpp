#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "core/angles.h"
#include "core/euler_continuity.h"
#include "core/rate_map.h"
#include "core/singular_values.h"
#include "test_util.h"

namespace gd {
namespace {

TEST(RateMap, YxzAtPitch80IsTheIssuesMatrix) {
  const auto m = rate_map(default_order(), {0.0, 80.0, 0.0});
  ASSERT_TRUE(m);
  const double t = std::tan(deg_to_rad(80.0)), sec = 1.0 / std::cos(deg_to_rad(80.0));
  // Rows outer, middle, inner; glm stores m[column][row].
  const double want[3][3] = {{0, 1, t}, {1, 0, 0}, {0, 0, sec}};
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col)
      EXPECT_NEAR((*m)[col][row], want[row][col], 1e-12) << row << "," << col;
  EXPECT_NEAR(t, 5.671, 5e-4);
  EXPECT_NEAR(sec, 5.759, 5e-4);
  EXPECT_NEAR(rate_gain(*m), 8.113, 5e-4);
}

TEST(RateMap, AgreesWithFiniteDifferencesOfTheSolvedAngles) {
  // Turn the body by w h and -w h (world frame), solve the stack continuously from the current
  // angles, and difference: (angles(+h) - angles(-h)) / 2h must equal rate_map * w.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-180.0, 180.0);
  std::normal_distribution<double> n(0.0, 1.0);
  constexpr double h = 1e-4;  // radians
  double worst = 0.0;
  int cases = 0;
  for (const EulerOrder& o : all_orders()) {
    for (int k = 0; k < 300; ++k) {
      const EulerAngles a{angle(rng), angle(rng), angle(rng)};
      if (lock_reach(o, a) < 0.1) continue;  // away from lock (gain below about 4.5)
      const glm::dvec3 w = glm::normalize(glm::dvec3(n(rng), n(rng), n(rng)));
      const glm::dmat3 r = euler_matrix<double>(o, a);
      const EulerAngles plus = nearest_euler(o, test::rotation(w, h) * r, a);
      const EulerAngles minus = nearest_euler(o, test::rotation(w, -h) * r, a);
      const glm::dvec3 fd = glm::radians(plus - minus) / (2.0 * h);
      const glm::dvec3 rates = *rate_map(o, a) * w;
      worst = std::max(worst, glm::length(fd - rates));
      ++cases;
    }
  }
  std::printf(
      "[ figures  ] rate map vs finite differences, %d cases: worst |difference| %.3g "
      "rad/s for |w| = 1 rad/s\n",
      cases, worst);
  EXPECT_GT(cases, 12 * 200);
  EXPECT_LT(worst, 1e-5);
}

TEST(RateMap, NoneExactlyAtLockAndPresentJustOutside) {
  for (const EulerOrder& o : all_orders()) {
    for (double lock :
         o.is_proper() ? std::vector<double>{0.0, 180.0} : std::vector<double>{90.0, -90.0}) {
      EXPECT_FALSE(rate_map(o, {10.0, lock, 20.0})) << o.name();
      const double inside = rad_to_deg(std::asin(kExactLock * (1.0 - 1e-6)));
      const double outside = rad_to_deg(std::asin(kExactLock * (1.0 + 1e-6)));
      EXPECT_FALSE(rate_map(o, {10.0, lock + inside, 20.0})) << o.name();
      const auto m = rate_map(o, {10.0, lock - outside, 20.0});
      ASSERT_TRUE(m) << o.name();
      // Just outside, some angular velocity needs about 1.4e7 times its rate.
      EXPECT_GT(rate_gain(*m), 1e7) << o.name();
      EXPECT_TRUE(std::isfinite(rate_gain(*m))) << o.name();
    }
  }
}

TEST(RateMap, GainAndDeterminantFollowTheLockMeasure) {
  // |det map| = 1 / reach and gain = 1 / sqrt(1 - sqrt(1 - reach^2)), reach = 1 - measure
  // (lock_info): the rate blow-up is the lock measure's other face. For Tait-Bryan orders that
  // is gain = 1 / sqrt(1 - |sin b|), whatever the outer and inner angles.
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> angle(-180.0, 180.0);
  for (const EulerOrder& o : all_orders()) {
    for (int n = 0; n < 500; ++n) {
      const EulerAngles a{angle(rng), angle(rng), angle(rng)};
      const auto m = rate_map(o, a);
      ASSERT_TRUE(m);
      const double reach = lock_reach(o, a);
      EXPECT_NEAR(reach, 1.0 - lock_info(o, a).measure, 1e-15) << o.name();
      EXPECT_NEAR(std::fabs(glm::determinant(*m)) * reach, 1.0, 1e-9) << o.name();
      const double gain = rate_gain(*m);
      // 1 - sqrt(1 - r^2) written as r^2 / (1 + sqrt(1 - r^2)), which does not cancel.
      const double shortfall = reach * reach / (1.0 + std::sqrt(1.0 - reach * reach));
      EXPECT_NEAR(gain * std::sqrt(shortfall), 1.0, 1e-9) << o.name();
      if (!o.is_proper()) {
        EXPECT_NEAR(gain, 1.0 / std::sqrt(1.0 - std::fabs(std::sin(deg_to_rad(a[1])))),
                    1e-8 * gain);
      }
      // The map's middle singular value is always 1 (J has two orthonormal columns).
      EXPECT_NEAR(singular_values(*m)[1], 1.0, 1e-9) << o.name();
    }
  }
}

TEST(SingularValues, KnownValuesUnderRandomRotations) {
  std::mt19937 rng(7);
  for (int n = 0; n < 1000; ++n) {
    const glm::dmat3 u = glm::mat3_cast(test::random_dquat(rng));
    const glm::dmat3 v = glm::mat3_cast(test::random_dquat(rng));
    const glm::dmat3 d(glm::dvec3(3.0, 0.0, 0.0), glm::dvec3(0.0, -2.0, 0.0),
                       glm::dvec3(0.0, 0.0, 1e-6));
    const glm::dvec3 s = singular_values(u * d * glm::transpose(v));
    EXPECT_NEAR(s[0], 3.0, 1e-12);
    EXPECT_NEAR(s[1], 2.0, 1e-12);
    EXPECT_NEAR(s[2], 1e-6, 1e-14);  // the small one keeps its precision
  }
  const glm::dvec3 zero = singular_values(glm::dmat3(0.0));
  EXPECT_EQ(zero, glm::dvec3(0.0));
  // Rank one: (1, 2, 2) outer (1, 0, 0) has the single value 3.
  const glm::dvec3 r1 =
      singular_values(glm::dmat3(glm::dvec3(1, 2, 2), glm::dvec3(0.0), glm::dvec3(0.0)));
  EXPECT_NEAR(r1[0], 3.0, 1e-15);
  EXPECT_EQ(r1[1], 0.0);
}

}  // namespace
}  // namespace gd
