#include "core/quaternion_math.h"

#include <cmath>
#include <cstdio>

namespace gd {

glm::quat hamilton_product(const glm::quat& a, const glm::quat& b) {
  return glm::quat(a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,   // w
                   a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,   // x
                   a.w * b.y + a.y * b.w + a.z * b.x - a.x * b.z,   // y
                   a.w * b.z + a.z * b.w + a.x * b.y - a.y * b.x);  // z
}

glm::quat lecture_inverse(const glm::quat& q) {
  const float n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  return glm::quat(q.w / n2, -q.x / n2, -q.y / n2, -q.z / n2);
}

glm::vec3 rotate_by_sandwich(const glm::quat& q, const glm::vec3& v) {
  const glm::quat p(0.0f, v.x, v.y, v.z);  // pure quaternion
  const glm::quat r = hamilton_product(hamilton_product(q, p), lecture_inverse(q));
  return {r.x, r.y, r.z};
}

namespace {
std::string number(float v, int precision) {
  if (std::fabs(v) < 0.5f * std::pow(10.0f, -precision)) v = 0.0f;  // no "-0.000"
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", precision, static_cast<double>(v));
  return buf;
}
}  // namespace

std::string format_quat(const glm::quat& q, int precision) {
  return "w=" + number(q.w, precision) + " x=" + number(q.x, precision) +
         " y=" + number(q.y, precision) + " z=" + number(q.z, precision);
}

}  // namespace gd
