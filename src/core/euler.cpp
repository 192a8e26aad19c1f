#include "core/euler.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "core/angles.h"

namespace gd {

int EulerOrder::parity() const {
  const int i = static_cast<int>(axes[0]), j = static_cast<int>(axes[1]);
  return (j - i + 3) % 3 == 1 ? 1 : -1;
}

std::string EulerOrder::name() const {
  return {axis_letter(axes[0]), axis_letter(axes[1]), axis_letter(axes[2])};
}

const std::array<EulerOrder, 12>& all_orders() {
  using A = Axis;
  static const std::array<EulerOrder, 12> orders = {{
      {{A::X, A::Y, A::Z}},
      {{A::X, A::Z, A::Y}},
      {{A::Y, A::X, A::Z}},
      {{A::Y, A::Z, A::X}},
      {{A::Z, A::X, A::Y}},
      {{A::Z, A::Y, A::X}},
      {{A::X, A::Y, A::X}},
      {{A::X, A::Z, A::X}},
      {{A::Y, A::X, A::Y}},
      {{A::Y, A::Z, A::Y}},
      {{A::Z, A::X, A::Z}},
      {{A::Z, A::Y, A::Z}},
  }};
  return orders;
}

EulerOrder default_order() { return {{Axis::Y, Axis::X, Axis::Z}}; }

std::optional<EulerOrder> parse_order(std::string_view name) {
  for (const EulerOrder& o : all_orders()) {
    if (o.name() == name) return o;
  }
  return std::nullopt;
}

template <typename T>
glm::mat<3, 3, T> euler_matrix(const EulerOrder& order, const EulerAngles& deg) {
  return axis_rotation<T>(order.axes[0], deg[0]) * axis_rotation<T>(order.axes[1], deg[1]) *
         axis_rotation<T>(order.axes[2], deg[2]);
}

template <typename T>
glm::qua<T> euler_quat(const EulerOrder& order, const EulerAngles& deg) {
  return axis_quat<T>(order.axes[0], deg[0]) * axis_quat<T>(order.axes[1], deg[1]) *
         axis_quat<T>(order.axes[2], deg[2]);
}

template glm::mat<3, 3, float> euler_matrix<float>(const EulerOrder&, const EulerAngles&);
template glm::mat<3, 3, double> euler_matrix<double>(const EulerOrder&, const EulerAngles&);
template glm::qua<float> euler_quat<float>(const EulerOrder&, const EulerAngles&);
template glm::qua<double> euler_quat<double>(const EulerOrder&, const EulerAngles&);

glm::mat3 gimbal_frame(const EulerOrder& order, const EulerAngles& deg, Gimbal g) {
  glm::mat3 r(1.0f);
  for (int k = 0; k <= static_cast<int>(g); ++k) r = r * axis_rotation(order.axes[k], deg[k]);
  return r;
}

template <typename T>
std::array<glm::vec<3, T>, 3> gimbal_axes(const EulerOrder& order, const EulerAngles& deg) {
  std::array<glm::vec<3, T>, 3> u;
  glm::mat<3, 3, T> carried(T(1));  // rotation of the gimbals outside gimbal k
  for (int k = 0; k < 3; ++k) {
    u[k] = carried * axis_vector<T>(order.axes[k]);
    carried = carried * axis_rotation<T>(order.axes[k], deg[k]);
  }
  return u;
}

template std::array<glm::vec<3, float>, 3> gimbal_axes<float>(const EulerOrder&,
                                                              const EulerAngles&);
template std::array<glm::vec<3, double>, 3> gimbal_axes<double>(const EulerOrder&,
                                                                const EulerAngles&);

double lock_reach(const EulerOrder& order, const EulerAngles& deg) {
  const SinCos b = sincos_deg(deg[1]);
  return order.is_proper() ? std::fabs(b.s) : std::fabs(b.c);
}

LockInfo lock_info(const EulerOrder& order, const EulerAngles& deg) {
  const double reach = lock_reach(order, deg);
  LockInfo info;
  info.measure = std::clamp(1.0 - reach, 0.0, 1.0);
  info.locked = reach <= std::sin(deg_to_rad(kLockedDegrees));
  info.near = reach <= std::sin(deg_to_rad(kNearLockDegrees));
  const std::array<glm::vec3, 3> u = gimbal_axes(order, deg);
  // The outer and middle axes are always perpendicular, so their cross product is unit length.
  info.lost = glm::normalize(glm::cross(u[0], u[1]));
  return info;
}

namespace {

// Below this reach (within 30 degrees of lock) outer and inner are refined; see tait_bryan.
constexpr double kRefineBelow = 0.5;

// The order's axes and entries R(row, col) of a matrix, read in double.
template <typename T>
struct Entries {
  const glm::mat<3, 3, T>& r;
  int i, j, k;  // outer, middle, and the third axis
  double s;     // the order's parity
  double operator()(int row, int col) const { return static_cast<double>(r[col][row]); }
};

template <typename T>
Entries<T> entries(const EulerOrder& order, const glm::mat<3, 3, T>& r) {
  const int i = static_cast<int>(order.axes[0]);
  const int j = static_cast<int>(order.axes[1]);
  return {r, i, j, 3 - i - j, static_cast<double>(order.parity())};
}

// The reach read from the matrix: |cos b| (Tait-Bryan) or |sin b| (proper), from row i.
template <typename T>
double matrix_reach(const EulerOrder& order, const Entries<T>& m) {
  return order.is_proper() ? std::hypot(m(m.i, m.j), m(m.i, m.k))
                           : std::hypot(m(m.i, m.i), m(m.i, m.j));
}

// Shifts a and c (radians) so that a + c (sum) or a - c (!sum) equals the given value, moving
// each by half the change so that the other combination is kept.
void set_combination(double& a, double& c, bool sum, double value) {
  const double d = std::remainder(value - (sum ? a + c : a - c), 2.0 * kPi);
  a = std::remainder(a + 0.5 * d, 2.0 * kPi);
  c = std::remainder(c + (sum ? 0.5 * d : -0.5 * d), 2.0 * kPi);
}

// Tait-Bryan R = Ri(a) Rj(b) Rk(c): R[i][k] = s sin b, R[i][i] = cos b cos c,
// R[i][j] = -s cos b sin c, R[k][k] = cos a cos b, R[j][k] = -s sin a cos b. Near lock a and c
// come from entries of size cos b, so the input's rounding is amplified by 1 / cos b in each;
// the combination that lock leaves defined comes from sums of entries scaled by 1 + |sin b|:
//   s (a + c) = atan2(R[j][i] + R[k][j], R[j][j] - R[k][i])   (exact lock when s sin b = 1)
//   s (c - a) = atan2(R[j][i] - R[k][j], R[j][j] + R[k][i])   (exact lock when s sin b = -1)
template <typename T>
glm::dvec3 tait_bryan(const Entries<T>& m, double reach, double tolerance) {
  const auto [i, j, k, s] = std::tuple(m.i, m.j, m.k, m.s);
  const double b = std::atan2(s * m(i, k), reach);
  if (reach <= tolerance) return {std::atan2(s * m(k, j), m(j, j)), b, 0.0};
  double a = std::atan2(-s * m(j, k), m(k, k));
  double c = std::atan2(-s * m(i, j), m(i, i));
  if (reach < kRefineBelow) {
    if (s * b >= 0) {
      set_combination(a, c, true, s * std::atan2(m(j, i) + m(k, j), m(j, j) - m(k, i)));
    } else {
      set_combination(a, c, false, -s * std::atan2(m(j, i) - m(k, j), m(j, j) + m(k, i)));
    }
  }
  return {a, b, c};
}

// Proper Euler R = Ri(a) Rj(b) Ri(c): R[i][i] = cos b, R[i][j] = sin b sin c,
// R[i][k] = s sin b cos c, R[j][i] = sin a sin b, R[k][i] = -s cos a sin b. As above, near lock:
//   s (a + c) = atan2(R[k][j] - R[j][k], R[j][j] + R[k][k])   (exact lock at b = 0)
//   s (a - c) = atan2(R[k][j] + R[j][k], R[j][j] - R[k][k])   (exact lock at b = 180)
template <typename T>
glm::dvec3 proper_euler(const Entries<T>& m, double reach, double tolerance) {
  const auto [i, j, k, s] = std::tuple(m.i, m.j, m.k, m.s);
  const double b = std::atan2(reach, m(i, i));
  // Column j of R is Ri(a) e_j whatever b is (0 or 180 degrees here).
  if (reach <= tolerance) return {std::atan2(s * m(k, j), m(j, j)), b, 0.0};
  double a = std::atan2(m(j, i), -s * m(k, i));
  double c = std::atan2(m(i, j), s * m(i, k));
  if (reach < kRefineBelow) {
    if (m(i, i) >= 0) {
      set_combination(a, c, true, s * std::atan2(m(k, j) - m(j, k), m(j, j) + m(k, k)));
    } else {
      set_combination(a, c, false, s * std::atan2(m(k, j) + m(j, k), m(j, j) - m(k, k)));
    }
  }
  return {a, b, c};
}

template <typename T>
EulerAngles decompose(const EulerOrder& order, const glm::mat<3, 3, T>& r, double tolerance) {
  const Entries<T> m = entries(order, r);
  const double reach = matrix_reach(order, m);
  const glm::dvec3 rad =
      order.is_proper() ? proper_euler(m, reach, tolerance) : tait_bryan(m, reach, tolerance);
  return {rad_to_deg(rad[0]), rad_to_deg(rad[1]), rad_to_deg(rad[2])};
}

}  // namespace

EulerAngles matrix_to_euler(const EulerOrder& order, const glm::mat3& r) {
  return decompose(order, r, kExactLockFloat);
}

EulerAngles matrix_to_euler(const EulerOrder& order, const glm::dmat3& r) {
  return decompose(order, r, kExactLock);
}

EulerAngles quat_to_euler(const EulerOrder& order, const glm::quat& q) {
  return matrix_to_euler(order, glm::mat3_cast(glm::normalize(q)));
}

EulerAngles quat_to_euler(const EulerOrder& order, const glm::dquat& q) {
  return matrix_to_euler(order, glm::mat3_cast(glm::normalize(q)));
}

bool matrix_at_lock(const EulerOrder& order, const glm::dmat3& r) {
  return matrix_reach(order, entries(order, r)) <= kExactLock;
}

}  // namespace gd
