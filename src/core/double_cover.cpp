#include "core/double_cover.h"

namespace gd {

namespace {
template <typename T>
glm::qua<T> nearer(const glm::qua<T>& q, const glm::qua<T>& previous) {
  return glm::dot(q, previous) < T(0) ? -q : q;
}
}  // namespace

glm::quat negated(const glm::quat& q) { return -q; }
glm::dquat negated(const glm::dquat& q) { return -q; }

glm::quat nearest_sign(const glm::quat& q, const glm::quat& previous) {
  return nearer(q, previous);
}
glm::dquat nearest_sign(const glm::dquat& q, const glm::dquat& previous) {
  return nearer(q, previous);
}

}  // namespace gd
