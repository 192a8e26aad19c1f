#include "core/euler_solutions.h"

#include <cmath>
#include <cstdio>

#include "core/angles.h"

namespace gd {

namespace {

EulerAngles other_solution(const EulerOrder& order, const EulerAngles& s) {
  double b = -s[1];
  if (!order.is_proper()) b = s[1] >= 0.0 ? 180.0 - s[1] : -180.0 - s[1];
  return {wrap_deg(s[0] + 180.0), b, wrap_deg(s[2] + 180.0)};
}

// Which combination survives at lock, from the sign the lock gives the inner axis: Tait-Bryan
// orders lock with s sin b = +1 (sum) or -1 (difference), s the order's parity; proper orders
// with b = 0 (sum) or 180 (difference). Equivalently: sign of u_outer . u_inner.
bool lock_keeps_sum(const EulerOrder& order, const EulerAngles& s) {
  const double b = s[1];
  if (order.is_proper()) return b < 90.0;
  return (order.parity() > 0) == (b > 0.0);
}

}  // namespace

EulerSolutions euler_solutions(const EulerOrder& order, const glm::dmat3& r) {
  EulerSolutions out;
  const EulerAngles first = matrix_to_euler(order, r);
  out.angles.push_back({wrap_deg(first[0]), first[1], wrap_deg(first[2])});
  if (matrix_at_lock(order, r)) {
    const EulerAngles& a = out.angles[0];
    const bool sum = lock_keeps_sum(order, a);
    out.lock = LockedCombination{sum, wrap_deg(sum ? a[0] + a[2] : a[0] - a[2])};
  } else {
    out.angles.push_back(other_solution(order, out.angles[0]));
  }
  return out;
}

EulerSolutions euler_solutions(const EulerOrder& order, const glm::dquat& q) {
  return euler_solutions(order, glm::mat3_cast(glm::normalize(q)));
}

std::string describe_lock(const EulerOrder& order, const LockedCombination& lock) {
  char buf[128];
  // The angles by the HUD's names, the gimbals after: a line broken before "inner Z = 10.0"
  // would say the inner angle is 10.
  const char sign = lock.sum ? '+' : '-';
  std::snprintf(buf, sizeof buf,
                "a %c c = %.1f deg (outer %c %c inner %c): at lock only the %s is defined", sign,
                std::fabs(lock.degrees) < 0.05 ? 0.0 : lock.degrees,  // no "-0.0"
                axis_letter(order.axes[0]), sign, axis_letter(order.axes[2]),
                lock.sum ? "sum" : "difference");
  return buf;
}

}  // namespace gd
