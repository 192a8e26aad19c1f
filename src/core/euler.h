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
  // +1 when outer and middle are XY, YZ or ZX (XYZ YZX ZXY XYX YZY ZXZ): the outer, middle and
  // remaining axes are a cyclic permutation of X, Y, Z. -1 otherwise.
  int parity() const;
  std::string name() const;  // "YXZ"
  Axis axis(Gimbal g) const { return axes[static_cast<int>(g)]; }
  bool operator==(const EulerOrder& o) const { return axes == o.axes; }
  bool operator!=(const EulerOrder& o) const { return !(*this == o); }
};

// All 12 orders: the six Tait-Bryan orders, then the six proper Euler orders.
const std::array<EulerOrder, 12>& all_orders();
EulerOrder default_order();                                    // YXZ: heading, pitch, bank
std::optional<EulerOrder> parse_order(std::string_view name);  // exactly "XYZ" ... "ZYZ"

// Angles in degrees: outer, middle, inner.
using EulerAngles = glm::dvec3;

// R = R_outer(a) R_middle(b) R_inner(c). Templates on the scalar like axis_rotation: float by
// default, double for numbers the app shows.
template <typename T = float>
glm::mat<3, 3, T> euler_matrix(const EulerOrder& order, const EulerAngles& deg);
template <typename T = float>
glm::qua<T> euler_quat(const EulerOrder& order, const EulerAngles& deg);

// The rotation that carries gimbal g: R_outer * ... * R_g. Ring g is drawn with it.
glm::mat3 gimbal_frame(const EulerOrder& order, const EulerAngles& deg, Gimbal g);

// World-space axis each gimbal turns about now: the outer's is world-fixed, each inner one is
// carried by the gimbals outside it. These are the columns of the map from gimbal rates to
// angular velocity: w = u_outer da + u_middle db + u_inner dc.
template <typename T = float>
std::array<glm::vec<3, T>, 3> gimbal_axes(const EulerOrder& order, const EulerAngles& deg);

// |cos b| for Tait-Bryan orders, |sin b| for proper Euler orders: the size of the determinant of
// the map from gimbal rates to angular velocity, i.e. how much of the three-dimensional rotation
// rate the gimbals can still reach. 0 at lock, 1 as far from it as possible. For both families
// it is also sin(distance of the middle angle from its nearest lock angle).
double lock_reach(const EulerOrder& order, const EulerAngles& deg);

// Closeness to gimbal lock in [0, 1], 1 = locked: measure = 1 - lock_reach.
struct LockInfo {
  double measure = 0.0;
  bool locked = false;   // within kLockedDegrees of the lock angle
  bool near = false;     // within kNearLockDegrees: rings are highlighted
  glm::vec3 lost{0.0f};  // unit direction no gimbal rate reaches at lock: u_outer x u_middle
};
constexpr double kLockedDegrees = 0.5;
constexpr double kNearLockDegrees = 15.0;

LockInfo lock_info(const EulerOrder& order, const EulerAngles& deg);

// Exact lock, as the solvers see it (not the 0.5 degree display band above): the reach is at
// most this. For double input the middle angle is then within 1e-7 rad of its lock angle, and
// the one answer given there (inner 0) rebuilds the matrix to within 2e-7. The rate map does not
// exist there (rate_map.h).
constexpr double kExactLock = 1e-7;
// The same for float matrices: float rounding (6e-8 an entry) must not decide how a locked
// turn is split between outer and inner, so the band is wider.
constexpr double kExactLockFloat = 1e-6;

// Decomposes a rotation matrix into angles for an order. Middle angle in [-90, 90] for
// Tait-Bryan and [0, 180] for proper Euler. At exact lock (reach read from the matrix at most
// kExactLock, or kExactLockFloat for a float matrix) the split between outer and inner is not
// unique: the inner angle is set to 0 and the outer takes the whole turn (no NaN). Outer and
// inner in [-180, 180]. Precondition: r is a rotation to its precision.
EulerAngles matrix_to_euler(const EulerOrder& order, const glm::mat3& r);
EulerAngles matrix_to_euler(const EulerOrder& order, const glm::dmat3& r);
// Normalises q first (in its own precision); q must not be zero.
EulerAngles quat_to_euler(const EulerOrder& order, const glm::quat& q);
EulerAngles quat_to_euler(const EulerOrder& order, const glm::dquat& q);

// Whether matrix_to_euler(order, r) takes its at-lock branch for this double matrix.
bool matrix_at_lock(const EulerOrder& order, const glm::dmat3& r);

}  // namespace gd
