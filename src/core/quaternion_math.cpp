#include "core/quaternion_math.h"

#include <cmath>
#include <cstdio>

namespace gd {

namespace {

template <typename T>
glm::qua<T> product(const glm::qua<T>& a, const glm::qua<T>& b) {
  return glm::qua<T>(a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,   // w
                     a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,   // x
                     a.w * b.y + a.y * b.w + a.z * b.x - a.x * b.z,   // y
                     a.w * b.z + a.z * b.w + a.x * b.y - a.y * b.x);  // z
}

template <typename T>
glm::qua<T> inverse(const glm::qua<T>& q) {
  const T n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  return glm::qua<T>(q.w / n2, -q.x / n2, -q.y / n2, -q.z / n2);
}

template <typename T>
glm::vec<3, T> sandwich(const glm::qua<T>& q, const glm::vec<3, T>& v) {
  const glm::qua<T> p(T(0), v.x, v.y, v.z);  // pure quaternion
  const glm::qua<T> r = product(product(q, p), inverse(q));
  return {r.x, r.y, r.z};
}

}  // namespace

glm::quat hamilton_product(const glm::quat& a, const glm::quat& b) { return product(a, b); }
glm::dquat hamilton_product(const glm::dquat& a, const glm::dquat& b) { return product(a, b); }
glm::quat lecture_inverse(const glm::quat& q) { return inverse(q); }
glm::dquat lecture_inverse(const glm::dquat& q) { return inverse(q); }

glm::vec3 rotate_by_sandwich(const glm::quat& q, const glm::vec3& v) { return sandwich(q, v); }
glm::dvec3 rotate_by_sandwich(const glm::dquat& q, const glm::dvec3& v) { return sandwich(q, v); }

SandwichSteps sandwich_steps(const glm::dquat& q, const glm::dvec3& v) {
  SandwichSteps s;
  s.q = q;
  s.pure = glm::dquat(0.0, v.x, v.y, v.z);
  s.qv = product(q, s.pure);
  s.q_inverse = inverse(q);
  s.result = product(s.qv, s.q_inverse);
  s.rotated = {s.result.x, s.result.y, s.result.z};
  return s;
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
