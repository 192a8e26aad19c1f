// Verbs for the forms of one orientation (the lecture's section 6): set it as a quaternion, a
// matrix or an axis and angle; show a vector under the sandwich product q v q^-1; show the
// converter panel with the orientation in four forms.
#include <array>

#include "app/state/motion.h"
#include "app/verbs/verb_args.h"
#include "app/verbs/verbs.h"
#include "core/axis_angle.h"
#include "core/euler_solutions.h"
#include "core/user_orientation.h"

namespace gd::verbs {

namespace {

constexpr ModeSet kThreeD = kAllModes & ~mode_bit(Mode::Complex);
constexpr const char* kThreeDWhy = "sets the 3D orientation, which complex mode does not show";
constexpr double kMaxEntry = 1e6;

// set quaternion W X Y Z | set matrix R00 .. R22 (rows) | set axis X Y Z DEGREES
enum Form { kQuaternion, kMatrix, kAxis };

std::string parse_set(const Verb::Words& a, std::string_view, Command& c) {
  const char* usage =
      "set quaternion W X Y Z, set matrix R00 R01 R02 R10 R11 R12 R20 R21 R22 "
      "(rows) or set axis X Y Z DEGREES";
  if (a.empty()) return std::string("'set' needs a form: ") + usage;
  const std::string_view form = a[0];
  const size_t want = form == "quaternion" ? 4 : form == "matrix" ? 9 : form == "axis" ? 4 : 0;
  if (want == 0) return "bad form " + quoted(form) + ": expected quaternion, matrix or axis";
  c.count = form == "quaternion" ? kQuaternion : form == "matrix" ? kMatrix : kAxis;
  if (a.size() - 1 != want)
    return "'set " + std::string(form) + "' takes " + std::to_string(want) + " numbers, got " +
           std::to_string(a.size() - 1) + " (" + usage + ")";
  for (size_t k = 1; k < a.size(); ++k) {
    const auto v = parse_number(a[k], kMaxEntry);
    if (!v) return "bad number " + quoted(a[k]) + ": expected a number up to 1e6";
    c.values.push_back(*v);
  }
  // The checks that need the whole form: a zero quaternion or axis, a matrix that is no rotation.
  if (c.count == kQuaternion) {
    const auto q = quat_from_user(c.values[0], c.values[1], c.values[2], c.values[3]);
    if (!q) return "'set quaternion': " + q.error;
  } else if (c.count == kMatrix) {
    std::array<double, 9> rows{};
    for (size_t k = 0; k < 9; ++k) rows[k] = c.values[k];
    const RotationCheck check = check_rotation(matrix_from_rows(rows));
    if (!check.ok()) return "'set matrix': " + check.problem;
  } else if (!axis_angle_quat({c.values[0], c.values[1], c.values[2]}, c.values[3])) {
    return "'set axis': " +
           axis_angle_quat({c.values[0], c.values[1], c.values[2]}, c.values[3]).error;
  }
  return {};
}

// The orientation a `set` names, as a unit quaternion (and what normalising it changed).
glm::dquat orientation_of(const Command& c, std::string& note) {
  const std::vector<double>& v = c.values;
  if (c.count == kQuaternion) {
    const auto q = quat_from_user(v[0], v[1], v[2], v[3]);
    note = q.note.empty() ? "" : "set quaternion: " + q.note;
    return *q.value;
  }
  if (c.count == kMatrix) {
    std::array<double, 9> rows{};
    for (size_t k = 0; k < 9; ++k) rows[k] = v[k];
    return glm::normalize(glm::quat_cast(matrix_from_rows(rows)));
  }
  return *axis_angle_quat({v[0], v[1], v[2]}, v[3]).value;
}

void apply_set(DemoState& s, const Command& c) {
  std::string note;
  const glm::dquat q = orientation_of(c, note);
  // The stack takes the angles of that orientation in its order (the first solution).
  if (s.mode == Mode::Euler || s.mode == Mode::Split)
    s.angles = euler_solutions(s.order, q).angles[0];
  if (s.mode != Mode::Euler) {
    const glm::quat f(static_cast<float>(q.w), static_cast<float>(q.x), static_cast<float>(q.y),
                      static_cast<float>(q.z));
    s.quat.set(f);
    s.matrix.set(glm::mat3_cast(glm::dquat(q)));
  }
  s.note = note;
}

std::string parse_vector(const Verb::Words& a, std::string_view, Command& c) {
  if (a.size() == 1 && (a[0] == "off" || a[0] == "toggle")) {
    c.sw = a[0] == "off" ? Switch::Off : Switch::Toggle;
    return {};
  }
  if (a.size() != 3)
    return "'vector' takes X Y Z (or off, or toggle), got " + std::to_string(a.size()) + " words";
  if (auto e = parse_vec3(a, 0, 100.0, "bad vector component ", "a number from -100 to 100", c.vec);
      !e.empty())
    return e;
  if (glm::length(c.vec) < 1e-9) return "'vector' needs a direction: (0, 0, 0) has none to show";
  c.sw = Switch::On;
  return {};
}

// The toggle (a key) shows example 6.1's v = (1, 1, 1), the lecture's vector.
void apply_vector(DemoState& s, const Command& c) {
  if (c.sw == Switch::Off || (c.sw == Switch::Toggle && s.vector)) s.vector.reset();
  else if (c.sw == Switch::Toggle) s.vector = glm::dvec3(1.0, 1.0, 1.0);
  else s.vector = c.vec;
}

std::string parse_forms(const Verb::Words& a, std::string_view, Command& c) {
  if (auto e = expect_args("forms", 1, a, "forms on|off|toggle"); !e.empty()) return e;
  return parse_switch(a[0], nullptr, "on|off|toggle", c.sw);
}

void apply_forms(DemoState& s, const Command& c) {
  s.forms = c.sw == Switch::Toggle ? !s.forms : c.sw == Switch::On;
}

std::string says_forms(const DemoState& s) {
  return std::string("forms: ") + (s.forms ? "on" : "off");
}

}  // namespace

const std::vector<Verb>& forms() {
  static const std::vector<Verb> rows = {
      state_verb("set", "quaternion W X Y Z or matrix R00 .. R22 or axis X Y Z DEGREES",
                 "set the orientation in any form (a non-unit q is normalised, with a note; a "
                 "matrix must be a rotation within 1e-3); euler mode: the stack's angles for it",
                 parse_set, apply_set)
          .moving()
          .only_in(kThreeD, kThreeDWhy),
      state_verb("vector", "X Y Z or off or toggle",
                 "show v and q v q^-1 (q: the current orientation) as arrows, with the HUD's "
                 "steps: (0, v), q v, (q v) q^-1; toggle: v = (1, 1, 1) or off",
                 parse_vector, apply_vector),
      state_verb("forms", "on|off|toggle",
                 "the converter panel: the orientation as Euler angles (both solutions), axis "
                 "and angle, quaternion and matrix",
                 parse_forms, apply_forms)
          .saying(says_forms),
  };
  return rows;
}

}  // namespace gd::verbs
