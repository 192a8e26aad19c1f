#include "app/state/state.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/angles.h"
#include "core/axis_angle.h"
#include "core/euler_solutions.h"
#include "core/quaternion_math.h"
#include "core/rate_map.h"

namespace gd {

const char* mode_name(Mode m) {
  switch (m) {
    case Mode::Euler: return "euler";
    case Mode::Quaternion: return "quaternion";
    case Mode::Matrix: return "matrix";
    case Mode::Split: return "split";
    case Mode::Complex: return "complex";
  }
  return "?";
}

glm::mat3 DemoState::orientation_in(Mode m) const {
  switch (m) {
    case Mode::Euler: return euler_matrix(order, angles);
    case Mode::Quaternion:
    case Mode::Split:
    case Mode::Complex: return glm::mat3_cast(quat.q());
    case Mode::Matrix: return matrix.r();
  }
  return glm::mat3(1.0f);
}

glm::quat DemoState::orientation_quat_in(Mode m) const {
  switch (m) {
    case Mode::Euler: return euler_quat(order, angles);
    case Mode::Quaternion:
    case Mode::Split:
    case Mode::Complex: return quat.q();
    // A drifted matrix is no rotation; GLM's conversion reads it as if it were one.
    case Mode::Matrix: return glm::quat_cast(matrix.r());
  }
  return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
}

EulerAngles DemoState::display_angles() const {
  if (mode == Mode::Euler || mode == Mode::Split) return angles;
  return matrix_to_euler(order, orthonormalise(orientation()));
}

bool caption_shown(const DemoState& s) { return !s.caption.empty() && s.caption_mode == s.mode; }

glm::dvec3 eye_direction(const Camera& c) {
  const double yaw = deg_to_rad(c.yaw_deg), pitch = deg_to_rad(c.pitch_deg);
  return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)};
}

double view_angle_deg(const Camera& a, const Camera& b) {
  const double c = glm::dot(eye_direction(a), eye_direction(b));
  return rad_to_deg(std::acos(std::clamp(c, -1.0, 1.0)));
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

namespace {

// The current orientation in double precision, from the store that holds it (a matrix as it
// is, so that exact entries give exact axes and angles).
glm::dmat3 orientation_double(const DemoState& s) {
  switch (s.mode) {
    case Mode::Euler: return euler_matrix<double>(s.order, s.angles);
    case Mode::Matrix: return glm::dmat3(s.matrix.r());
    default: {
      const glm::quat q = s.quat.q();
      return glm::mat3_cast(glm::normalize(glm::dquat(q.w, q.x, q.y, q.z)));
    }
  }
}

std::string vec3(const glm::dvec3& v) {
  return "[" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + "]";
}

// axis_angle, euler_solutions, vector (when shown), complex (in complex mode).
void add_forms_json(std::ostringstream& o, const DemoState& s) {
  const glm::dmat3 r = orientation_double(s);
  const AxisAngle aa = axis_angle(r);
  o << " \"axis_angle\": {\"axis\": " << vec3(aa.axis) << ", \"angle_deg\": " << num(aa.degrees)
    << "},\n \"euler_solutions\": [";
  const EulerSolutions e = euler_solutions(s.order, r);
  for (size_t i = 0; i < e.angles.size(); ++i) o << (i ? ", " : "") << vec3(e.angles[i]);
  o << "]";
  if (s.vector) {
    const SandwichSteps st = sandwich_steps(glm::quat_cast(r), *s.vector);
    o << ",\n \"vector\": {\"v\": " << vec3(*s.vector) << ", \"rotated\": " << vec3(st.rotated)
      << ", \"qv\": {\"w\": " << num(st.qv.w) << ", \"x\": " << num(st.qv.x)
      << ", \"y\": " << num(st.qv.y) << ", \"z\": " << num(st.qv.z) << "}}";
  }
  if (s.mode == Mode::Complex)
    o << ",\n \"complex\": {\"re\": " << num(s.z.real()) << ", \"im\": " << num(s.z.imag())
      << ", \"length\": " << num(complex_length(s.z))
      << ", \"angle_deg\": " << num(complex_angle_deg(s.z)) << "}";
  o << "\n";
}

}  // namespace
// The rate map, its gain and the last interpolation (app/verbs/verbs_motion.cpp).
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
  o << ",\n \"drag\": ";
  if (const auto& d = s.drag) {
    o << "{\"target\": \""
      << (d->ring ? (d->ring == Gimbal::Outer    ? "ring outer"
                     : d->ring == Gimbal::Middle ? "ring middle"
                                                 : "ring inner")
                  : "arcball")
      << "\", \"from\": [" << num(d->from.x) << ", " << num(d->from.y) << "], \"to\": ["
      << num(d->to.x) << ", " << num(d->to.y)
      << "], \"active\": " << (d->active ? "true" : "false");
    if (d->ring) {
      o << ", \"ring_deg\": " << num(d->ring_degrees) << "}";
    } else {
      o << ", \"dq\": {\"w\": " << num(d->dq.w) << ", \"x\": " << num(d->dq.x)
        << ", \"y\": " << num(d->dq.y) << ", \"z\": " << num(d->dq.z)
        << "}, \"angle_deg\": " << num(d->asked_deg) << ", \"refused_deg\": " << num(d->refused_deg)
        << "}";
    }
  } else {
    o << "null";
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
    << ", \"exaggerate_bits\": " << s.matrix.exaggerate_bits() << ",\n";
  add_forms_json(o, s);
  o << "}\n";
  return o.str();
}

}  // namespace gd
