#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "core/angles.h"
#include "core/euler.h"
#include "core/euler_solutions.h"
#include "test_util.h"

namespace gd {
namespace {

using test::max_diff;

constexpr double kRebuild = 1e-6;  // every solution rebuilds the matrix to this

// Lock angles of the middle gimbal, degrees.
std::vector<double> lock_angles(const EulerOrder& o) {
  return o.is_proper() ? std::vector<double>{0.0, 180.0} : std::vector<double>{90.0, -90.0};
}

// Worst rebuild error over the solutions of r, and whether their count was `count`.
double worst_rebuild(const EulerOrder& o, const glm::dmat3& r, const EulerSolutions& s) {
  double worst = 0.0;
  for (const EulerAngles& a : s.angles)
    worst = std::max(worst, max_diff(euler_matrix<double>(o, a), r));
  return worst;
}

// The same angle, modulo 360.
double angle_gap(double a, double b) { return std::fabs(std::remainder(a - b, 360.0)); }

TEST(EulerSolutions, TwoForRandomOrientationsInEveryOrder) {
  std::mt19937 rng(1011);
  double worst = 0.0;
  int wrong_count = 0, not_first = 0, out_of_range = 0;
  constexpr int kCases = 10'000;
  for (int n = 0; n < kCases; ++n) {
    const glm::dquat q = test::random_dquat(rng);
    const glm::dmat3 r = glm::mat3_cast(q);
    for (const EulerOrder& o : all_orders()) {
      const EulerSolutions s = euler_solutions(o, r);
      wrong_count += s.angles.size() != 2 || s.lock.has_value();
      worst = std::max(worst, worst_rebuild(o, r, s));
      const EulerAngles first = matrix_to_euler(o, r);
      not_first += angle_gap(s.angles[0][0], first[0]) > 1e-12 || s.angles[0][1] != first[1] ||
                   angle_gap(s.angles[0][2], first[2]) > 1e-12;
      for (const EulerAngles& a : s.angles) {
        out_of_range += a[0] <= -180.0 || a[0] > 180.0 || a[2] <= -180.0 || a[2] > 180.0;
      }
      // The second solution's middle angle lies in the other half: |b| >= 90 (Tait-Bryan) or
      // b <= 0 (proper), so it is a different triple.
      const double b2 = s.angles.back()[1];
      out_of_range += o.is_proper() ? b2 > 0.0 : std::fabs(b2) < 90.0;
      // The quaternion overload solves the same orientation.
      const EulerSolutions sq = euler_solutions(o, q);
      worst = std::max(worst, worst_rebuild(o, r, sq));
    }
  }
  std::printf("[ figures  ] %d random orientations x 12 orders: worst rebuild %.3g\n", kCases,
              worst);
  EXPECT_LT(worst, 1e-12);  // double precision away from lock
  EXPECT_EQ(wrong_count, 0);
  EXPECT_EQ(not_first, 0);
  EXPECT_EQ(out_of_range, 0);
}

TEST(EulerSolutions, NearLockBothSolutionsRebuildAndOneIsTheInput) {
  // Middle angle 1.01e-7 .. 1e-3 rad from lock, either side: still two solutions, one of them
  // the angles the matrix was built from.
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> angle(-179.0, 179.0), exponent(std::log10(1.01e-7), -3.0);
  std::bernoulli_distribution side;
  double worst = 0.0, worst_input = 0.0;
  int cases = 0, wrong_count = 0;
  for (const EulerOrder& o : all_orders()) {
    for (double lock : lock_angles(o)) {
      for (int n = 0; n < 500; ++n, ++cases) {
        const double delta = rad_to_deg(std::pow(10.0, exponent(rng)));
        const EulerAngles in{angle(rng), lock + (side(rng) ? delta : -delta), angle(rng)};
        // Built both ways: from the angles' matrices, and through the quaternion, whose matrix
        // has small entries made as differences of large terms (absolute rounding 1e-16).
        for (const glm::dmat3& r :
             {euler_matrix<double>(o, in), glm::dmat3(glm::mat3_cast(euler_quat<double>(o, in)))}) {
          const EulerSolutions s = euler_solutions(o, r);
          wrong_count += s.angles.size() != 2;
          worst = std::max(worst, worst_rebuild(o, r, s));
          double best = 1e9;
          for (const EulerAngles& a : s.angles) {
            best = std::min(best, std::max({angle_gap(a[0], in[0]), angle_gap(a[1], in[1]),
                                            angle_gap(a[2], in[2])}));
          }
          worst_input = std::max(worst_input, best);
        }
      }
    }
  }
  std::printf(
      "[ figures  ] %d near-lock cases (1e-7..1e-3 rad): worst rebuild %.3g, worst "
      "distance to the input angles %.3g deg\n",
      cases, worst, worst_input);
  EXPECT_EQ(wrong_count, 0);
  EXPECT_LT(worst, 1e-12);
  // Outer and inner alone are ill-conditioned here (rounding times 1 / reach): recovered only
  // to about 1e-16 / 1e-7 rad, but the rebuild stays exact.
  EXPECT_LT(worst_input, 1e-5);
}

TEST(EulerSolutions, AtExactLockOneSolutionAndTheDefinedCombination) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-179.0, 179.0);
  for (const EulerOrder& o : all_orders()) {
    for (double lock : lock_angles(o)) {
      for (int n = 0; n < 200; ++n) {
        const EulerAngles in{angle(rng), lock, angle(rng)};
        const glm::dmat3 r = euler_matrix<double>(o, in);
        const EulerSolutions s = euler_solutions(o, r);
        ASSERT_EQ(s.angles.size(), 1u) << o.name();
        ASSERT_TRUE(s.lock) << o.name();
        EXPECT_EQ(s.angles[0][2], 0.0) << o.name();  // matrix_to_euler's choice: inner 0
        EXPECT_LT(worst_rebuild(o, r, s), 1e-12) << o.name();
        // The defined combination is the input's own sum or difference.
        const double want = s.lock->sum ? in[0] + in[2] : in[0] - in[2];
        EXPECT_LT(angle_gap(s.lock->degrees, want), 1e-9) << o.name() << " lock " << lock;
        // Sum when the outer and inner axes point the same way, difference when opposite.
        const auto u = gimbal_axes<double>(o, in);
        EXPECT_NEAR(glm::dot(u[0], u[2]), s.lock->sum ? 1.0 : -1.0, 1e-12) << o.name();
      }
    }
  }
}

TEST(EulerSolutions, LockEdgeIsTheTolerance) {
  // Exact lock holds when the reach read from the matrix is at most kExactLock (1e-7): the
  // middle angle within asin(1e-7) rad of lock. Just inside: one solution, rebuilding to 2e-7
  // (2 reach). Just outside: two.
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> angle(-179.0, 179.0);
  double worst_inside = 0.0;
  for (const EulerOrder& o : all_orders()) {
    for (double lock : lock_angles(o)) {
      for (double side : {-1.0, 1.0}) {
        for (int n = 0; n < 50; ++n) {
          const double a = angle(rng), c = angle(rng);
          const double inside = rad_to_deg(std::asin(kExactLock * (1.0 - 1e-6)));
          const double outside = rad_to_deg(std::asin(kExactLock * (1.0 + 1e-6)));
          const glm::dmat3 ri = euler_matrix<double>(o, {a, lock + side * inside, c});
          const glm::dmat3 ro = euler_matrix<double>(o, {a, lock + side * outside, c});
          EXPECT_TRUE(matrix_at_lock(o, ri)) << o.name();
          EXPECT_FALSE(matrix_at_lock(o, ro)) << o.name();
          const EulerSolutions si = euler_solutions(o, ri), so = euler_solutions(o, ro);
          EXPECT_EQ(si.angles.size(), 1u) << o.name();
          EXPECT_EQ(so.angles.size(), 2u) << o.name();
          worst_inside = std::max(worst_inside, worst_rebuild(o, ri, si));
          EXPECT_LT(worst_rebuild(o, ro, so), 1e-12) << o.name();
        }
      }
    }
  }
  std::printf("[ figures  ] just inside the lock tolerance: worst rebuild %.3g\n", worst_inside);
  EXPECT_LT(worst_inside, 2.0 * kExactLock + 1e-15);
  EXPECT_LT(worst_inside, kRebuild);
}

TEST(EulerSolutions, FloatMatricesUseTheWiderBand) {
  // Reach 5e-7: a double matrix has two solutions; a float one is locked (inner 0), because
  // float rounding must not split the turn.
  const EulerOrder o = default_order();
  const EulerAngles in{30.0, 90.0 - rad_to_deg(std::asin(5e-7)), 20.0};
  EXPECT_EQ(euler_solutions(o, euler_matrix<double>(o, in)).angles.size(), 2u);
  EXPECT_EQ(matrix_to_euler(o, euler_matrix<float>(o, in))[2], 0.0);
  EXPECT_NEAR(matrix_to_euler(o, euler_matrix<double>(o, in))[2], 20.0, 1e-6);
}

TEST(EulerSolutions, FloatMatricesNearLockRebuild) {
  // A float matrix 2e-6 .. 1e-4 rad from lock (outside the float band): outer and inner alone
  // carry float rounding times 1 / reach, up to 0.03 rad, but the decomposition makes the
  // combination that lock leaves defined exact, so the float matrix is rebuilt to float rounding.
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> angle(-179.0, 179.0), exponent(std::log10(2e-6), -4.0);
  double worst = 0.0;
  for (const EulerOrder& o : all_orders()) {
    for (double lock : lock_angles(o)) {
      for (int n = 0; n < 200; ++n) {
        const double delta = rad_to_deg(std::pow(10.0, exponent(rng)));
        const EulerAngles in{angle(rng), lock - delta, angle(rng)};
        const glm::mat3 r = glm::mat3_cast(euler_quat<float>(o, in));
        const EulerAngles back = matrix_to_euler(o, r);
        worst = std::max(worst, max_diff(euler_matrix<double>(o, back), glm::dmat3(r)));
      }
    }
  }
  std::printf("[ figures  ] float matrices near lock: worst rebuild %.3g\n", worst);
  EXPECT_LT(worst, 2e-6);  // the float matrix itself is a rotation only to a few 1e-7
}

TEST(EulerSolutions, SecondSolutionFormulas) {
  const EulerAngles in{30.0, 40.0, 50.0};
  const EulerOrder yxz = default_order(), zxz = *parse_order("ZXZ");
  const EulerSolutions tb = euler_solutions(yxz, euler_matrix<double>(yxz, in));
  ASSERT_EQ(tb.angles.size(), 2u);
  EXPECT_NEAR(tb.angles[1][0], -150.0, 1e-9);  // 30 + 180, wrapped
  EXPECT_NEAR(tb.angles[1][1], 140.0, 1e-9);   // 180 - 40
  EXPECT_NEAR(tb.angles[1][2], -130.0, 1e-9);  // 50 + 180, wrapped
  const EulerSolutions pe = euler_solutions(zxz, euler_matrix<double>(zxz, in));
  ASSERT_EQ(pe.angles.size(), 2u);
  EXPECT_NEAR(pe.angles[0][1], 40.0, 1e-9);
  EXPECT_NEAR(pe.angles[1][0], -150.0, 1e-9);
  EXPECT_NEAR(pe.angles[1][1], -40.0, 1e-9);
  EXPECT_NEAR(pe.angles[1][2], -130.0, 1e-9);
}

TEST(EulerSolutions, LockIsDescribedInWords) {
  // YXZ at +90: the inner Z axis is carried onto -Y, opposite the outer: only the difference.
  const EulerOrder o = default_order();
  const EulerSolutions up = euler_solutions(o, euler_matrix<double>(o, {30.0, 90.0, 20.0}));
  ASSERT_TRUE(up.lock);
  EXPECT_FALSE(up.lock->sum);
  EXPECT_NEAR(up.lock->degrees, 10.0, 1e-9);
  EXPECT_EQ(describe_lock(o, *up.lock),
            "a - c = 10.0 deg (outer Y - inner Z): at lock only the difference is defined");
  const EulerSolutions down = euler_solutions(o, euler_matrix<double>(o, {30.0, -90.0, 20.0}));
  ASSERT_TRUE(down.lock);
  EXPECT_TRUE(down.lock->sum);
  EXPECT_NEAR(down.lock->degrees, 50.0, 1e-9);
  EXPECT_EQ(describe_lock(o, *down.lock),
            "a + c = 50.0 deg (outer Y + inner Z): at lock only the sum is defined");
}

}  // namespace
}  // namespace gd
