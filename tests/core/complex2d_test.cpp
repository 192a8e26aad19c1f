// LECTURE.md section 5: complex numbers rotate in 2D.
#include <gtest/gtest.h>

#include <random>

#include "core/complex2d.h"

namespace gd {
namespace {

TEST(Complex2D, ProductFormula) {
  const Complex p = complex_multiply({1, 2}, {3, 4});  // (3 - 8) + (4 + 6)i
  EXPECT_EQ(p, Complex(-5, 10));
  EXPECT_EQ(complex_multiply({0, 1}, {0, 1}), Complex(-1, 0));  // i i = -1
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int n = 0; n < 1000; ++n) {
    const Complex z(u(rng), u(rng)), w(u(rng), u(rng));
    EXPECT_NEAR(std::abs(complex_multiply(z, w) - z * w), 0.0, 1e-14);
  }
}

TEST(Complex2D, MagnitudesMultiplyAnglesAdd) {
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int n = 0; n < 1000; ++n) {
    const Complex z(u(rng), u(rng)), w(u(rng), u(rng));
    const Complex zw = complex_multiply(z, w);
    EXPECT_NEAR(complex_length(zw), complex_length(z) * complex_length(w), 1e-12);
    const double sum = complex_angle_deg(z) + complex_angle_deg(w);
    EXPECT_NEAR(std::remainder(complex_angle_deg(zw) - sum, 360.0), 0.0, 1e-9);
  }
  // 2 at 30 degrees times 3 at 50: 6 at 80.
  const Complex a = 2.0 * unit_complex(30), b = 3.0 * unit_complex(50);
  EXPECT_NEAR(complex_length(complex_multiply(a, b)), 6.0, 1e-14);
  EXPECT_NEAR(complex_angle_deg(complex_multiply(a, b)), 80.0, 1e-12);
}

TEST(Complex2D, UnitNumbersTurn) {
  EXPECT_EQ(unit_complex(90), Complex(0, 1));
  EXPECT_EQ(unit_complex(180), Complex(-1, 0));
  EXPECT_NEAR(complex_length(unit_complex(37)), 1.0, 1e-15);
  Complex z(1, 0);
  for (int n = 0; n < 12; ++n) z = complex_multiply(z, unit_complex(30));
  EXPECT_NEAR(std::abs(z - Complex(1, 0)), 0.0, 1e-14);  // twelve turns of 30: once round
  EXPECT_EQ(complex_angle_deg({-1, 0}), 180.0);
  EXPECT_EQ(complex_angle_deg({-1, -0.0}), 180.0);  // (-180, 180]
  EXPECT_EQ(complex_angle_deg({0, 0}), 0.0);
  EXPECT_NEAR(complex_angle_deg({0, -2}), -90.0, 1e-15);
}

TEST(Complex2D, RotationScaleMatrix) {
  const Complex z(3, 4);
  const glm::dmat2 m = complex_matrix(z);
  // Rows [[a, -b], [b, a]]; glm stores m[column][row].
  EXPECT_EQ(m[0][0], 3.0);
  EXPECT_EQ(m[1][0], -4.0);
  EXPECT_EQ(m[0][1], 4.0);
  EXPECT_EQ(m[1][1], 3.0);
  EXPECT_EQ(glm::determinant(m), 25.0);  // |z|^2: scale by |z| = 5 in both directions
  const Complex w(-2, 7);
  const glm::dvec2 mw = m * glm::dvec2(w.real(), w.imag());
  const Complex zw = complex_multiply(z, w);
  EXPECT_EQ(mw.x, zw.real());
  EXPECT_EQ(mw.y, zw.imag());
  // A unit number's matrix is the 2D rotation.
  const glm::dmat2 r = complex_matrix(unit_complex(90));
  EXPECT_EQ(r * glm::dvec2(1, 0), glm::dvec2(0, 1));
}

}  // namespace
}  // namespace gd
