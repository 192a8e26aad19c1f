#include "core/euler.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"

namespace gd {

std::string EulerOrder::name() const {
  return {axis_letter(axes[0]), axis_letter(axes[1]), axis_letter(axes[2])};
}

const std::array<EulerOrder, 12>& all_orders() {
  using A = Axis;
  static const std::array<EulerOrder, 12> orders = {{
      {{A::X, A::Y, A::Z}}, {{A::X, A::Z, A::Y}}, {{A::Y, A::X, A::Z}},
      {{A::Y, A::Z, A::X}}, {{A::Z, A::X, A::Y}}, {{A::Z, A::Y, A::X}},
      {{A::X, A::Y, A::X}}, {{A::X, A::Z, A::X}}, {{A::Y, A::X, A::Y}},
      {{A::Y, A::Z, A::Y}}, {{A::Z, A::X, A::Z}}, {{A::Z, A::Y, A::Z}},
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

glm::mat3 euler_matrix(const EulerOrder& order, const EulerAngles& deg) {
  return axis_rotation(order.axes[0], deg[0]) * axis_rotation(order.axes[1], deg[1]) *
         axis_rotation(order.axes[2], deg[2]);
}

glm::quat euler_quat(const EulerOrder& order, const EulerAngles& deg) {
  return axis_quat(order.axes[0], deg[0]) * axis_quat(order.axes[1], deg[1]) *
         axis_quat(order.axes[2], deg[2]);
}

glm::mat3 gimbal_frame(const EulerOrder& order, const EulerAngles& deg, Gimbal g) {
  glm::mat3 r(1.0f);
  for (int k = 0; k <= static_cast<int>(g); ++k) r = r * axis_rotation(order.axes[k], deg[k]);
  return r;
}

std::array<glm::vec3, 3> gimbal_axes(const EulerOrder& order, const EulerAngles& deg) {
  std::array<glm::vec3, 3> u;
  glm::mat3 carried(1.0f);  // rotation of the gimbals outside gimbal k
  for (int k = 0; k < 3; ++k) {
    u[k] = carried * axis_vector(order.axes[k]);
    carried = carried * axis_rotation(order.axes[k], deg[k]);
  }
  return u;
}

LockInfo lock_info(const EulerOrder& order, const EulerAngles& deg) {
  const SinCos b = sincos_deg(deg[1]);
  const double reach = order.is_proper() ? std::fabs(b.s) : std::fabs(b.c);
  LockInfo info;
  info.measure = std::clamp(1.0 - reach, 0.0, 1.0);
  // For both families reach = sin(distance of the middle angle from its lock angle).
  info.locked = reach <= std::sin(deg_to_rad(kLockedDegrees));
  info.near = reach <= std::sin(deg_to_rad(kNearLockDegrees));
  const std::array<glm::vec3, 3> u = gimbal_axes(order, deg);
  // The outer and middle axes are always perpendicular, so their cross product is unit length.
  info.lost = glm::normalize(glm::cross(u[0], u[1]));
  return info;
}

namespace {

// +1 when (i, j, k) is a cyclic permutation of (X, Y, Z), -1 otherwise.
int parity(int i, int j) { return ((j - i + 3) % 3 == 1) ? 1 : -1; }

// r(row, col) on GLM's column-major storage.
float at(const glm::mat3& r, int row, int col) { return r[col][row]; }

}  // namespace

EulerAngles matrix_to_euler(const EulerOrder& order, const glm::mat3& r) {
  const int i = static_cast<int>(order.axes[0]);
  const int j = static_cast<int>(order.axes[1]);
  const int k = 3 - i - j;  // the axis not in {i, j}
  const double s = parity(i, j);
  // Below this the middle angle is treated as locked: outer and inner cannot be told apart.
  constexpr double kSingular = 1e-6;
  double a = 0.0, b = 0.0, c = 0.0;
  if (!order.is_proper()) {
    // R = Ri(a) Rj(b) Rk(c): R[i][k] = s sin b, R[i][i] = cos b cos c, R[i][j] = -s cos b sin c,
    // R[k][k] = cos a cos b, R[j][k] = -s sin a cos b.
    const double cb = std::hypot(at(r, i, i), at(r, i, j));
    b = std::atan2(s * at(r, i, k), cb);
    if (cb > kSingular) {
      a = std::atan2(-s * at(r, j, k), at(r, k, k));
      c = std::atan2(-s * at(r, i, j), at(r, i, i));
    } else {
      a = std::atan2(s * at(r, k, j), at(r, j, j));
    }
  } else {
    // R = Ri(a) Rj(b) Ri(c): R[i][i] = cos b, R[i][j] = sin b sin c, R[i][k] = s sin b cos c,
    // R[j][i] = sin a sin b, R[k][i] = -s cos a sin b.
    const double sb = std::hypot(at(r, i, j), at(r, i, k));
    b = std::atan2(sb, at(r, i, i));
    if (sb > kSingular) {
      a = std::atan2(at(r, j, i), -s * at(r, k, i));
      c = std::atan2(at(r, i, j), s * at(r, i, k));
    } else {
      // Column j of R is Ri(a) e_j whatever b is (0 or 180 degrees here).
      a = std::atan2(s * at(r, k, j), at(r, j, j));
    }
  }
  return {rad_to_deg(a), rad_to_deg(b), rad_to_deg(c)};
}

EulerAngles quat_to_euler(const EulerOrder& order, const glm::quat& q) {
  return matrix_to_euler(order, glm::mat3_cast(glm::normalize(q)));
}

}  // namespace gd
