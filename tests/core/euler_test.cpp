#include <gtest/gtest.h>

#include <random>

#include "core/euler.h"
#include "core/quaternion_math.h"

namespace gd {
namespace {

float max_diff(const glm::mat3& a, const glm::mat3& b) {
  float m = 0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m = std::max(m, std::fabs(a[c][r] - b[c][r]));
  return m;
}

TEST(Euler, TwelveOrdersAllDistinctAndNamed) {
  const auto& orders = all_orders();
  ASSERT_EQ(orders.size(), 12u);
  int proper = 0;
  for (size_t i = 0; i < orders.size(); ++i) {
    proper += orders[i].is_proper();
    EXPECT_EQ(parse_order(orders[i].name()), orders[i]);
    for (size_t j = i + 1; j < orders.size(); ++j) EXPECT_NE(orders[i], orders[j]);
  }
  EXPECT_EQ(proper, 6);
  EXPECT_EQ(default_order().name(), "YXZ");
  EXPECT_FALSE(parse_order("XXY"));
  EXPECT_FALSE(parse_order("xyz"));
  EXPECT_FALSE(parse_order("XYZX"));
}

TEST(Euler, OrderMatrixIsProductOfAxisRotations) {
  const EulerAngles a{20.0, -35.0, 70.0};
  for (const EulerOrder& o : all_orders()) {
    const glm::mat3 want = axis_rotation(o.axes[0], a[0]) * axis_rotation(o.axes[1], a[1]) *
                           axis_rotation(o.axes[2], a[2]);
    EXPECT_LT(max_diff(euler_matrix(o, a), want), 1e-6f) << o.name();
    EXPECT_LT(max_diff(glm::mat3_cast(euler_quat(o, a)), want), 1e-6f) << o.name();
  }
}

TEST(Euler, OrderMatters) {
  // Slide 1: the same three angles in three orders give three orientations.
  const EulerAngles a{30.0, 40.0, 50.0};
  const glm::mat3 xyz = euler_matrix(*parse_order("XYZ"), a);
  const glm::mat3 zxy = euler_matrix(*parse_order("ZXY"), a);
  const glm::mat3 zyx = euler_matrix(*parse_order("ZYX"), a);
  EXPECT_GT(max_diff(xyz, zxy), 0.1f);
  EXPECT_GT(max_diff(xyz, zyx), 0.1f);
  EXPECT_GT(max_diff(zxy, zyx), 0.1f);
}

TEST(Euler, GimbalAxesAreCarriedOutward) {
  const EulerOrder o = default_order();  // Y outer, X middle, Z inner
  const EulerAngles a{90.0, 0.0, 0.0};
  const auto u = gimbal_axes(o, a);
  EXPECT_NEAR(glm::distance(u[0], glm::vec3(0, 1, 0)), 0, 1e-6);   // world-fixed
  EXPECT_NEAR(glm::distance(u[1], glm::vec3(0, 0, -1)), 0, 1e-6);  // X turned 90 about Y
  EXPECT_NEAR(glm::distance(u[2], glm::vec3(1, 0, 0)), 0, 1e-6);   // Z turned 90 about Y
  // Ring frames: ring k uses R_outer ... R_k; the inner ring turns with the aircraft.
  const EulerAngles b{10.0, 20.0, 30.0};
  EXPECT_LT(max_diff(gimbal_frame(o, b, Gimbal::Inner), euler_matrix(o, b)), 1e-6f);
  EXPECT_LT(max_diff(gimbal_frame(o, b, Gimbal::Outer), axis_rotation(Axis::Y, 10)), 1e-6f);
}

TEST(Euler, LockAtTheRightMiddleAngles) {
  for (const EulerOrder& o : all_orders()) {
    const std::vector<double> lock =
        o.is_proper() ? std::vector<double>{0.0, 180.0, -180.0} : std::vector<double>{90.0, -90.0};
    const std::vector<double> free = o.is_proper() ? std::vector<double>{90.0, -90.0, 45.0}
                                                   : std::vector<double>{0.0, 45.0, 180.0};
    for (double b : lock) {
      const LockInfo l = lock_info(o, {25.0, b, -40.0});
      EXPECT_TRUE(l.locked) << o.name() << " b=" << b;
      EXPECT_NEAR(l.measure, 1.0, 1e-9) << o.name() << " b=" << b;
      // Two gimbal axes coincide: outer and inner are parallel.
      const auto u = gimbal_axes(o, {25.0, b, -40.0});
      EXPECT_NEAR(std::fabs(glm::dot(u[0], u[2])), 1.0, 1e-6) << o.name();
      // The lost direction is reached by no gimbal.
      for (const glm::vec3& axis : u) EXPECT_NEAR(glm::dot(axis, l.lost), 0.0, 1e-6) << o.name();
    }
    for (double b : free) {
      const LockInfo l = lock_info(o, {25.0, b, -40.0});
      EXPECT_FALSE(l.locked) << o.name() << " b=" << b;
      EXPECT_LT(l.measure, 1.0 - 0.7) << o.name() << " b=" << b;
    }
  }
}

TEST(Euler, LockMeasureIsContinuousAndMonotonic) {
  const EulerOrder o = default_order();
  double last = -1;
  for (double b = 0; b <= 90.0; b += 1.0) {
    const LockInfo l = lock_info(o, {0, b, 0});
    EXPECT_GE(l.measure, last);
    EXPECT_GE(l.measure, 0.0);
    EXPECT_LE(l.measure, 1.0);
    EXPECT_NEAR(l.measure, 1.0 - std::fabs(std::cos(glm::radians(b))), 1e-6);
    last = l.measure;
  }
  EXPECT_TRUE(lock_info(o, {0, 89.7, 0}).locked);
  EXPECT_FALSE(lock_info(o, {0, 89.0, 0}).locked);
  EXPECT_TRUE(lock_info(o, {0, 80.0, 0}).near);
  EXPECT_FALSE(lock_info(o, {0, 70.0, 0}).near);
}

TEST(Euler, DeterminantOfRateMapMatchesMeasure) {
  // |det[u_outer u_middle u_inner]| is the reach; measure = 1 - reach.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-180, 180);
  for (const EulerOrder& o : all_orders()) {
    for (int n = 0; n < 50; ++n) {
      const EulerAngles a{d(rng), d(rng), d(rng)};
      const auto u = gimbal_axes(o, a);
      const double det = std::fabs(glm::determinant(glm::mat3(u[0], u[1], u[2])));
      EXPECT_NEAR(lock_info(o, a).measure, 1.0 - det, 1e-5) << o.name();
    }
  }
}

TEST(Euler, RoundTripAwayFromLock) {
  std::mt19937 rng(42);
  for (const EulerOrder& o : all_orders()) {
    std::uniform_real_distribution<double> outer(-179, 179), inner(-179, 179);
    std::uniform_real_distribution<double> middle =
        o.is_proper() ? std::uniform_real_distribution<double>(5, 175)
                      : std::uniform_real_distribution<double>(-85, 85);
    for (int n = 0; n < 200; ++n) {
      const EulerAngles a{outer(rng), middle(rng), inner(rng)};
      const EulerAngles back = quat_to_euler(o, euler_quat(o, a));
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[k], a[k], 2e-3) << o.name() << " k=" << k;
      const EulerAngles back_m = matrix_to_euler(o, euler_matrix(o, a));
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(back_m[k], a[k], 2e-3) << o.name() << " k=" << k;
    }
  }
}

TEST(Euler, DecompositionAtLockHasNoNaNAndReproducesTheMatrix) {
  for (const EulerOrder& o : all_orders()) {
    for (double b : o.is_proper() ? std::vector<double>{0, 180} : std::vector<double>{90, -90}) {
      const EulerAngles a{30.0, b, 40.0};
      const glm::mat3 r = euler_matrix(o, a);
      const EulerAngles back = matrix_to_euler(o, r);
      for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(back[k])) << o.name();
      EXPECT_EQ(back[2], 0.0) << o.name();
      EXPECT_LT(max_diff(euler_matrix(o, back), r), 1e-5f) << o.name() << " b=" << b;
    }
  }
}

}  // namespace
}  // namespace gd
