#include "core/quaternion_model.h"

#include <cmath>

namespace gd {

void QuaternionModel::rotate(Axis axis, double degrees, Frame frame) {
  rotate(axis_quat(axis, degrees), frame);
}

void QuaternionModel::rotate(const glm::quat& dq, Frame frame) {
  q_ = frame == Frame::Global ? dq * q_ : q_ * dq;
  if (renormalise_ && std::fabs(glm::dot(q_, q_) - 1.0f) > band_) {
    q_ = q_ / std::sqrt(glm::dot(q_, q_));
    ++renormalisations_;
  }
}

}  // namespace gd
