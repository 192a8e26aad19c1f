#include "core/user_orientation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/matrix_model.h"

namespace gd {

namespace {

std::string format(const char* fmt, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

// First entry (row, col) of r that is NaN or infinite, as "R12"; empty if none.
std::string non_finite_entry(const glm::dmat3& r) {
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col)
      if (!std::isfinite(r[col][row])) return "R" + std::to_string(row) + std::to_string(col);
  return {};
}

}  // namespace

RotationCheck check_rotation(const glm::dmat3& r, double tolerance) {
  RotationCheck c;
  if (const std::string bad = non_finite_entry(r); !bad.empty()) {
    c.det = c.orthogonality = std::nan("");
    c.problem = "not a rotation: entry " + bad + " is not a finite number";
    return c;
  }
  c.det = glm::determinant(r);
  c.orthogonality = orthonormality_error(r);
  std::string p;
  if (std::fabs(c.det - 1.0) > tolerance) {
    p = format("det R = %.6g, not 1 within %g", c.det, tolerance);
    if (c.det < 0.0) p += " (a reflection)";
  }
  if (c.orthogonality > tolerance) {
    if (!p.empty()) p += "; ";
    p += format("||R^T R - I|| = %.6g, not 0 within %g (rows not orthonormal)", c.orthogonality,
                tolerance);
  }
  if (!p.empty()) c.problem = "not a rotation: " + p;
  return c;
}

glm::dmat3 matrix_from_rows(const std::array<double, 9>& v) {
  return glm::transpose(glm::dmat3(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]));
}

Checked<glm::dquat> quat_from_user(double w, double x, double y, double z) {
  const double q[4] = {w, x, y, z};
  const char* names = "wxyz";
  for (int k = 0; k < 4; ++k) {
    if (!std::isfinite(q[k]))
      return checked_error<glm::dquat>(std::string("component ") + names[k] +
                                       " is not a finite number");
  }
  // Scale by the largest component first so that the length neither underflows nor overflows.
  const double big = std::max({std::fabs(w), std::fabs(x), std::fabs(y), std::fabs(z)});
  if (big == 0.0) return checked_error<glm::dquat>("the zero quaternion is not a rotation");
  const glm::dquat scaled(w / big, x / big, y / big, z / big);
  const double length = big * glm::length(scaled);
  Checked<glm::dquat> c;
  c.value = scaled / glm::length(scaled);
  if (std::fabs(length - 1.0) > kUnitQuatNote)
    c.note = format("normalised: |q| was %.6g, a rotation needs 1", length);
  return c;
}

}  // namespace gd
