// Orientation stored as one unit quaternion; each step multiplies in a small rotation.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/axis.h"
#include "core/frame.h"

namespace gd {

class QuaternionModel {
 public:
  // Renormalise when |q.q - 1| exceeds this band. q.q is cheaper than |q| and, near 1,
  // |q.q - 1| is about 2 | |q| - 1 |.
  static constexpr float kDefaultBand = 1e-6f;

  const glm::quat& q() const { return q_; }
  void set(const glm::quat& q) { q_ = q; }
  void reset() {
    q_ = glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
    renormalisations_ = 0;
  }

  // Global: q <- dq q.  Local: q <- q dq.
  void rotate(Axis axis, double degrees, Frame frame);
  void rotate(const glm::quat& dq, Frame frame);

  bool renormalise_enabled() const { return renormalise_; }
  void set_renormalise(bool on) { renormalise_ = on; }
  float band() const { return band_; }
  void set_band(float band) { band_ = band; }
  std::uint64_t renormalisations() const { return renormalisations_; }
  float length() const { return glm::length(q_); }

 private:
  glm::quat q_{1.0f, 0.0f, 0.0f, 0.0f};
  bool renormalise_ = true;
  float band_ = kDefaultBand;
  std::uint64_t renormalisations_ = 0;
};

}  // namespace gd
