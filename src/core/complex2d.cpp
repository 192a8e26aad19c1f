#include "core/complex2d.h"

#include <cmath>

#include "core/angles.h"

namespace gd {

Complex complex_multiply(const Complex& z, const Complex& w) {
  const double a = z.real(), b = z.imag(), c = w.real(), d = w.imag();
  return {a * c - b * d, a * d + b * c};
}

double complex_length(const Complex& z) { return std::hypot(z.real(), z.imag()); }

double complex_angle_deg(const Complex& z) {
  if (z.real() == 0.0 && z.imag() == 0.0) return 0.0;
  return wrap_deg(rad_to_deg(std::atan2(z.imag(), z.real())));
}

Complex unit_complex(double degrees) {
  const SinCos t = sincos_deg(degrees);
  return {t.c, t.s};
}

glm::dmat2 complex_matrix(const Complex& z) {
  const double a = z.real(), b = z.imag();
  return glm::dmat2(a, b,    // first column: (a, b)
                    -b, a);  // second column: (-b, a)
}

}  // namespace gd
