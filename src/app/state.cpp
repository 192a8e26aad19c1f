#include "app/state.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/rate_map.h"

namespace gd {

const char* mode_name(Mode m) {
  switch (m) {
    case Mode::Euler: return "euler";
    case Mode::Quaternion: return "quaternion";
    case Mode::Matrix: return "matrix";
    case Mode::Split: return "split";
  }
  return "?";
}

glm::mat3 DemoState::orientation_in(Mode m) const {
  switch (m) {
    case Mode::Euler: return euler_matrix(order, angles);
    case Mode::Quaternion:
    case Mode::Split: return glm::mat3_cast(quat.q());
    case Mode::Matrix: return matrix.r();
  }
  return glm::mat3(1.0f);
}

glm::quat DemoState::orientation_quat_in(Mode m) const {
  switch (m) {
    case Mode::Euler: return euler_quat(order, angles);
    case Mode::Quaternion:
    case Mode::Split: return quat.q();
    // A drifted matrix is no rotation; GLM's conversion reads it as if it were one.
    case Mode::Matrix: return glm::quat_cast(matrix.r());
  }
  return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
}

EulerAngles DemoState::display_angles() const {
  if (mode == Mode::Euler || mode == Mode::Split) return angles;
  return matrix_to_euler(order, orthonormalise(orientation()));
}

void start_over(DemoState& s) {
  DemoState fresh;
  fresh.hud = s.hud;
  fresh.hud_scale = s.hud_scale;
  s = std::move(fresh);
}

namespace {
// Fixed, locale-free formatting; tiny values and negative zero print as 0.
std::string num(double v) {
  if (std::fabs(v) < 5e-10) v = 0.0;
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}
}  // namespace

// ---- The rate map, its gain and the last interpolation (app/verbs_motion.cpp) ----
namespace {

// rate_map and rate_gain at the angles shown (null at exact lock, where the map does not
// exist), and last_interpolation (null before any).
void motion_fields(std::ostringstream& o, const DemoState& s, const EulerAngles& a) {
  const std::optional<glm::dmat3> map = rate_map(s.order, a);
  o << " \"rate_map\": ";
  if (map) {
    const glm::dmat3& m = *map;
    for (int row = 0; row < 3; ++row)
      o << (row ? ", [" : "[[") << num(m[0][row]) << ", " << num(m[1][row]) << ", "
        << num(m[2][row]) << "]";
    o << "], \"rate_gain\": " << num(rate_gain(m));
  } else {
    o << "null, \"rate_gain\": null";
  }
  o << ",\n \"last_interpolation\": ";
  if (const auto& l = s.last_interpolation) {
    o << "{\"method\": \"" << method_name(l->method) << "\", \"way\": ";
    if (l->way) o << "\"" << way_name(*l->way) << "\"";
    else o << "null";
    o << ", \"angle_deg\": " << num(l->angle_deg) << "}";
  } else {
    o << "null";
  }
  o << ",\n";
}

}  // namespace
// ---- end of the rate map block ----

std::string state_json(const DemoState& s) {
  const glm::mat3 r = s.orientation();
  const glm::quat q = s.orientation_quat();
  const EulerAngles a = s.display_angles();
  const LockInfo lock = lock_info(s.order, a);
  std::ostringstream o;
  o << "{\"mode\": \"" << mode_name(s.mode) << "\", \"frame\": \"" << frame_name(s.frame)
    << "\", \"order\": \"" << s.order.name() << "\", \"order_family\": \""
    << (s.order.is_proper() ? "proper-euler" : "tait-bryan") << "\",\n";
  o << " \"angles_deg\": [" << num(a[0]) << ", " << num(a[1]) << ", " << num(a[2]) << "],\n";
  o << " \"matrix\": [";
  for (int row = 0; row < 3; ++row) {
    o << (row ? ", [" : "[") << num(r[0][row]) << ", " << num(r[1][row]) << ", " << num(r[2][row])
      << "]";
  }
  o << "],\n";
  o << " \"quaternion\": {\"w\": " << num(q.w) << ", \"x\": " << num(q.x) << ", \"y\": " << num(q.y)
    << ", \"z\": " << num(q.z) << "}, \"quaternion_length\": " << num(glm::length(q)) << ",\n";
  o << " \"lock\": {\"measure\": " << num(lock.measure)
    << ", \"locked\": " << (lock.locked ? "true" : "false")
    << ", \"near\": " << (lock.near ? "true" : "false") << ", \"lost_direction\": ["
    << num(lock.lost.x) << ", " << num(lock.lost.y) << ", " << num(lock.lost.z) << "]},\n";
  motion_fields(o, s, a);
  o << " \"orthonormality_error\": " << num(orthonormality_error(r))
    << ", \"det\": " << num(glm::determinant(r))
    << ", \"renormalisations\": " << s.quat.renormalisations()
    << ", \"renormalise\": " << (s.quat.renormalise_enabled() ? "true" : "false")
    << ", \"orthonormalise\": " << (s.matrix.orthonormalise_enabled() ? "true" : "false")
    << ", \"exaggerate_bits\": " << s.matrix.exaggerate_bits() << "}\n";
  return o.str();
}

}  // namespace gd
