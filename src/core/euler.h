// The Euler gimbal stack: three nested gimbals in one of 12 orders.
//
// An order is written outer-to-inner. "YXZ" means the outer gimbal turns about Y, the middle about
// X as carried by the outer, the inner about Z as carried by both:
//     R = R_outer(a) * R_middle(b) * R_inner(c)
// read intrinsically (outer first), which is the same matrix as extrinsic inner first.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/axis.h"

namespace gd {

enum class Gimbal { Outer = 0, Middle = 1, Inner = 2 };

struct EulerOrder {
  std::array<Axis, 3> axes;  // outer, middle, inner

  bool is_proper() const { return axes[0] == axes[2]; }  // XYX etc.; else Tait-Bryan
  std::string name() const;                              // "YXZ"
  Axis axis(Gimbal g) const { return axes[static_cast<int>(g)]; }
  bool operator==(const EulerOrder& o) const { return axes == o.axes; }
  bool operator!=(const EulerOrder& o) const { return !(*this == o); }
};

// All 12 orders: the six Tait-Bryan orders, then the six proper Euler orders.
const std::array<EulerOrder, 12>& all_orders();
EulerOrder default_order();                          // YXZ: heading, pitch, bank
std::optional<EulerOrder> parse_order(std::string_view name);  // exactly "XYZ" ... "ZYZ"

// Angles in degrees: outer, middle, inner.
using EulerAngles = glm::dvec3;

glm::mat3 euler_matrix(const EulerOrder& order, const EulerAngles& deg);
glm::quat euler_quat(const EulerOrder& order, const EulerAngles& deg);

// The rotation that carries gimbal g: R_outer * ... * R_g. Ring g is drawn with it.
glm::mat3 gimbal_frame(const EulerOrder& order, const EulerAngles& deg, Gimbal g);

// World-space axis each gimbal turns about now: the outer's is world-fixed, each inner one is
// carried by the gimbals outside it.
std::array<glm::vec3, 3> gimbal_axes(const EulerOrder& order, const EulerAngles& deg);

// Closeness to gimbal lock in [0, 1], 1 = locked. The gimbal rates (da, db, dc) map to angular
// velocity through the columns (u_outer, u_middle, u_inner); the size of that map's determinant
// is |cos b| for Tait-Bryan orders and |sin b| for proper Euler orders, i.e. how much of the
// three-dimensional rotation rate the gimbals can still reach. measure = 1 - |det|.
struct LockInfo {
  double measure = 0.0;
  bool locked = false;      // within kLockedDegrees of the lock angle
  bool near = false;        // within kNearLockDegrees: rings are highlighted
  glm::vec3 lost{0.0f};     // unit direction no gimbal rate reaches at lock: u_outer x u_middle
};
constexpr double kLockedDegrees = 0.5;
constexpr double kNearLockDegrees = 15.0;

LockInfo lock_info(const EulerOrder& order, const EulerAngles& deg);

// Decomposes a rotation matrix into angles for an order. Middle angle in [-90, 90] for
// Tait-Bryan and [0, 180] for proper Euler. At lock the split between outer and inner is not
// unique: the inner angle is set to 0 and the outer takes the whole turn (no NaN).
EulerAngles matrix_to_euler(const EulerOrder& order, const glm::mat3& r);
EulerAngles quat_to_euler(const EulerOrder& order, const glm::quat& q);

}  // namespace gd
