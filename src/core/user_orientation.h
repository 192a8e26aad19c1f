// Orientations typed by a user (`set matrix`, `set quaternion`): checked before they are used.
#pragma once

#include <array>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/checked.h"

namespace gd {

// How far from a rotation a user's matrix may be: both |det R - 1| and ||R^T R - I||.
constexpr double kUserRotationTolerance = 1e-3;

struct RotationCheck {
  double det = 0.0;
  double orthogonality = 0.0;  // ||R^T R - I|| (Frobenius): 0 for a rotation
  std::string problem;         // empty when r is a rotation within the tolerance

  bool ok() const { return problem.empty(); }
};

// Says what is wrong, with the measured values: an entry that is not a finite number, det R
// (a negative one is a reflection), and/or the orthogonality error.
RotationCheck check_rotation(const glm::dmat3& r, double tolerance = kUserRotationTolerance);

// Rows as a user writes them (R00 R01 R02 R10 ...), into glm's column-major storage.
glm::dmat3 matrix_from_rows(const std::array<double, 9>& rows);

// |q| that differs from 1 by more than this is reported in the note when normalised.
constexpr double kUnitQuatNote = 1e-6;

// (w, x, y, z) as typed. Errors: a NaN or infinite component, or the zero quaternion (no
// rotation). Otherwise the value is normalised; the note says so when |q| was not 1.
Checked<glm::dquat> quat_from_user(double w, double x, double y, double z);

}  // namespace gd
