#include "core/singular_values.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace gd {

namespace {

// Rotates columns p and q of a (in place) so that they are orthogonal. Returns false when they
// already were, to rounding.
bool orthogonalise_pair(glm::dmat3& a, int p, int q) {
  const double alpha = glm::dot(a[p], a[p]);
  const double beta = glm::dot(a[q], a[q]);
  const double gamma = glm::dot(a[p], a[q]);
  if (std::fabs(gamma) <= std::numeric_limits<double>::epsilon() * std::sqrt(alpha * beta))
    return false;
  // The rotation that zeroes the (p, q) entry of a^T a (Golub and Van Loan, 8.4).
  const double zeta = (beta - alpha) / (2.0 * gamma);
  const double t = std::copysign(1.0, zeta) / (std::fabs(zeta) + std::sqrt(1.0 + zeta * zeta));
  const double c = 1.0 / std::sqrt(1.0 + t * t);
  const double s = c * t;
  const glm::dvec3 ap = a[p], aq = a[q];
  a[p] = c * ap - s * aq;
  a[q] = s * ap + c * aq;
  return true;
}

}  // namespace

glm::dvec3 singular_values(const glm::dmat3& m) {
  glm::dmat3 a = m;
  // Convergence is quadratic; a 3x3 needs a handful of sweeps. The cap only guards the loop.
  for (int sweep = 0; sweep < 60; ++sweep) {
    bool rotated = false;
    rotated |= orthogonalise_pair(a, 0, 1);
    rotated |= orthogonalise_pair(a, 0, 2);
    rotated |= orthogonalise_pair(a, 1, 2);
    if (!rotated) break;
  }
  double s[3] = {glm::length(a[0]), glm::length(a[1]), glm::length(a[2])};
  std::sort(s, s + 3, std::greater<double>());
  return {s[0], s[1], s[2]};
}

}  // namespace gd
