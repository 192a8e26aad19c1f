#include <gtest/gtest.h>

#include <cstdio>

#include "core/angles.h"
#include "core/euler_continuity.h"
#include "core/rate_map.h"
#include "test_util.h"

namespace gd {
namespace {

using test::max_diff;

double largest_step(const EulerAngles& a, const EulerAngles& b) {
  const glm::dvec3 d = glm::abs(a - b);
  return std::max({d.x, d.y, d.z});
}

TEST(EulerContinuity, MiddleGimbalTurnsThroughLockContinuously) {
  // Turning the middle gimbal from 20 degrees before lock to 20 after: re-solved every step, the
  // nearest solution is the straight path (outer and inner fixed, middle past the lock angle),
  // exact lock included; matrix_to_euler alone flips outer and inner by 180 after the lock.
  for (const EulerOrder& o : all_orders()) {
    const double lock = o.is_proper() ? 180.0 : 90.0;
    const double a = 30.0, c = 20.0;
    EulerAngles prev{a, lock - 20.0, c};
    double naive_jump = 0.0;
    EulerAngles naive_prev = matrix_to_euler(o, euler_matrix<double>(o, prev));
    for (int n = 1; n <= 400; ++n) {
      const EulerAngles in{a, lock - 20.0 + 0.1 * n, c};
      const glm::dmat3 r = euler_matrix<double>(o, in);
      const EulerAngles got = nearest_euler(o, r, prev);
      for (int k = 0; k < 3; ++k) ASSERT_NEAR(got[k], in[k], 1e-6) << o.name() << " n=" << n;
      const EulerAngles naive = matrix_to_euler(o, r);
      naive_jump = std::max(naive_jump, largest_step(naive, naive_prev));
      naive_prev = naive;
      prev = got;
    }
    EXPECT_GT(naive_jump, 150.0) << o.name();  // what nearest_euler avoids
  }
}

TEST(EulerContinuity, SpinPastLockHasNoJumps) {
  // A spin at a steady angular velocity about a fixed world axis whose path passes 0.5 degrees
  // from lock: the outer and inner angles swing fast near lock (the rate gain is about 160) but
  // each step stays within what the rate map allows, and every solution rebuilds the matrix.
  constexpr double kStepDeg = 0.01, kMissDeg = 0.5;
  for (const EulerOrder& o : all_orders()) {
    const double lock = o.is_proper() ? 0.0 : 90.0;
    const EulerAngles closest{40.0, lock + (o.is_proper() ? kMissDeg : -kMissDeg), -25.0};
    // The axis normal to the outer and middle axes turns the body past the lock, not into it.
    const auto u = gimbal_axes<double>(o, closest);
    const glm::dvec3 w = glm::normalize(glm::cross(u[0], u[1]));
    const glm::dmat3 r0 = euler_matrix<double>(o, closest);
    const auto at = [&](double deg) { return test::rotation(w, deg_to_rad(deg)) * r0; };
    EulerAngles prev = matrix_to_euler(o, at(-30.0));
    double outer_min = prev[0], outer_max = prev[0], min_reach = 1.0, worst_rebuild = 0.0;
    int too_fast = 0;
    for (double t = -30.0 + kStepDeg; t <= 30.0; t += kStepDeg) {
      const glm::dmat3 r = at(t);
      const EulerAngles got = nearest_euler(o, r, prev);
      worst_rebuild = std::max(worst_rebuild, max_diff(euler_matrix<double>(o, got), r));
      const double gain = std::max(rate_gain(*rate_map(o, prev)), rate_gain(*rate_map(o, got)));
      too_fast += largest_step(got, prev) > 1.5 * gain * kStepDeg;
      outer_min = std::min(outer_min, got[0]);
      outer_max = std::max(outer_max, got[0]);
      min_reach = std::min(min_reach, lock_reach(o, got));
      prev = got;
    }
    EXPECT_EQ(too_fast, 0) << o.name();
    EXPECT_LT(worst_rebuild, 1e-9) << o.name();
    EXPECT_LT(min_reach, std::sin(deg_to_rad(kMissDeg + 0.01))) << o.name();  // it did pass near
    EXPECT_GT(outer_max - outer_min, 90.0) << o.name();  // and the outer gimbal swung
  }
}

TEST(EulerContinuity, AtLockTheSplitFollowsThePreviousAngles) {
  // At lock only outer - inner is defined for YXZ at +90 (10 here); the split nearest the
  // previous (35, 89, 22) keeps both as close as possible: each moves by half the change.
  const EulerOrder o = default_order();
  const glm::dmat3 r = euler_matrix<double>(o, {30.0, 90.0, 20.0});
  const EulerAngles got = nearest_euler(o, r, {35.0, 89.0, 22.0});
  // previous difference 13, wanted 10: outer -1.5, inner +1.5
  EXPECT_NEAR(got[0], 33.5, 1e-9);
  EXPECT_NEAR(got[1], 90.0, 1e-9);
  EXPECT_NEAR(got[2], 23.5, 1e-9);
  EXPECT_LT(max_diff(euler_matrix<double>(o, got), r), 1e-12);
}

TEST(EulerContinuity, KeepsWholeTurnsOfThePrevious) {
  // Angles past 180 stay near the previous values rather than wrapping to (-180, 180].
  const EulerOrder o = default_order();
  const EulerAngles prev{539.0, 10.0, -400.0};
  const EulerAngles got = nearest_euler(o, euler_matrix<double>(o, {180.5, 10.0, -40.5}), prev);
  EXPECT_NEAR(got[0], 540.5, 1e-9);
  EXPECT_NEAR(got[1], 10.0, 1e-9);
  EXPECT_NEAR(got[2], -400.5, 1e-9);
}

}  // namespace
}  // namespace gd
