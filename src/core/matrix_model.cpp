#include "core/matrix_model.h"

#include <algorithm>
#include <cmath>

namespace gd {

void MatrixModel::rotate(Axis axis, double degrees, Frame frame) {
  rotate(axis_rotation(axis, degrees), frame);
}

void MatrixModel::rotate(const glm::mat3& dr, Frame frame) {
  r_ = frame == Frame::Global ? dr * r_ : r_ * dr;
  if (exaggerate_bits_ > 0) {
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) r_[c][k] = round_mantissa(r_[c][k], exaggerate_bits_);
  }
  if (orthonormalise_) {
    r_ = orthonormalise(r_);
    ++orthonormalisations_;
  }
}

float MatrixModel::orthonormality_error() const { return gd::orthonormality_error(r_); }
float MatrixModel::det() const { return glm::determinant(r_); }

namespace {
template <typename T>
T frobenius_error(const glm::mat<3, 3, T>& r) {
  const glm::mat<3, 3, T> e = glm::transpose(r) * r - glm::mat<3, 3, T>(T(1));
  T sum = T(0);
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) sum += e[c][k] * e[c][k];
  return std::sqrt(sum);
}
}  // namespace

float orthonormality_error(const glm::mat3& r) { return frobenius_error(r); }

glm::dmat3 nearest_rotation(const glm::dmat3& r) {
  glm::dmat3 x = r;
  // Converges quadratically; a drifted matrix (det 1.43, skewed by 14 degrees) needs about six.
  for (int i = 0; i < 50; ++i) {
    const glm::dmat3 next = 0.5 * (x + glm::transpose(glm::inverse(x)));
    double change = 0.0;
    for (int c = 0; c < 3; ++c) change = std::max(change, glm::length(next[c] - x[c]));
    x = next;
    if (change < 1e-14) break;
  }
  return x;
}

bool is_rotation(const glm::mat3& r, double tolerance) {
  const glm::dmat3 d(r);
  return orthonormality_error(d) <= tolerance && std::abs(glm::determinant(d) - 1.0) <= tolerance;
}
double orthonormality_error(const glm::dmat3& r) { return frobenius_error(r); }

glm::mat3 orthonormalise(const glm::mat3& r) {
  const glm::vec3 z = glm::normalize(r[2]);
  const glm::vec3 x = glm::normalize(r[0] - glm::dot(r[0], z) * z);
  const glm::vec3 y = glm::cross(z, x);  // right-handed: det = +1
  return glm::mat3(x, y, z);
}

float round_mantissa(float v, int bits) {
  if (bits <= 0 || bits >= 24 || v == 0.0f || !std::isfinite(v)) return v;
  int e = 0;
  const float m = std::frexp(v, &e);  // v = m * 2^e, 0.5 <= |m| < 1
  const float scale = std::ldexp(1.0f, bits);
  return std::ldexp(std::nearbyint(m * scale) / scale, e);
}

}  // namespace gd
