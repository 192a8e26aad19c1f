// Orientation stored as a float 3x3 matrix; each step multiplies in a small rotation. Without
// re-orthonormalisation the rounding of every product accumulates: the matrix starts to skew and
// scale (docs/lecture.md section 4).
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "core/axis.h"
#include "core/frame.h"

namespace gd {

class MatrixModel {
 public:
  const glm::mat3& r() const { return r_; }
  void set(const glm::mat3& r) { r_ = r; }
  void reset() {
    r_ = glm::mat3(1.0f);
    orthonormalisations_ = 0;
  }

  // Global: R <- dR R.  Local: R <- R dR.
  void rotate(Axis axis, double degrees, Frame frame);
  void rotate(const glm::mat3& dr, Frame frame);

  // When on, every update is followed by Gram-Schmidt re-orthonormalisation.
  bool orthonormalise_enabled() const { return orthonormalise_; }
  void set_orthonormalise(bool on) { orthonormalise_ = on; }
  std::uint64_t orthonormalisations() const { return orthonormalisations_; }

  // Drift exaggeration for the lecture: each product entry is rounded to this many mantissa
  // bits (0 = off, plain float with 24 bits). Must be labelled on screen when on.
  int exaggerate_bits() const { return exaggerate_bits_; }
  void set_exaggerate_bits(int bits) { exaggerate_bits_ = bits; }

  // ||R^T R - I|| (Frobenius) and det R: 0 and 1 for a pure rotation.
  float orthonormality_error() const;
  float det() const;

 private:
  glm::mat3 r_{1.0f};
  bool orthonormalise_ = false;
  int exaggerate_bits_ = 0;
  std::uint64_t orthonormalisations_ = 0;
};

float orthonormality_error(const glm::mat3& r);
double orthonormality_error(const glm::dmat3& r);
// Gram-Schmidt on the columns, starting from the third (the nose axis, +Z) so the direction the
// aircraft points in is kept exactly and the others are made perpendicular to it.
glm::mat3 orthonormalise(const glm::mat3& r);
// The rotation nearest r (the orthogonal factor of its polar decomposition, nearest in the
// Frobenius norm), by Newton's iteration R <- (R + R^-T) / 2. Precondition: det r > 0.
glm::dmat3 nearest_rotation(const glm::dmat3& r);
// Whether r is a rotation within `tolerance`: ||R^T R - I|| and |det R - 1| both at most it.
// The HUD calls a matrix a rotation, or reads an axis and angle off it as its own, only then.
constexpr double kRotationTolerance = 1e-3;
bool is_rotation(const glm::mat3& r, double tolerance = kRotationTolerance);
// Rounds a float to the given number of mantissa bits (1..24).
float round_mantissa(float v, int bits);

}  // namespace gd
