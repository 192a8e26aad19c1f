// The main HUD panel's lines: what the model shown holds, in a narrow column so that the panel
// leaves the stage its room. Full (every number the lecture uses) or compact (the essentials).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/screen/claims.h"
#include "app/screen/hud.h"
#include "app/screen/palette.h"
#include "core/axis_angle.h"
#include "core/euler_solutions.h"
#include "core/matrix_model.h"
#include "core/quaternion_math.h"
#include "core/rate_map.h"

namespace gd {

namespace {

std::string fmt(const char* f, double v) {
  if (std::fabs(v) < 5e-7) v = 0.0;  // no "-0.000"
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string matrix_row(const glm::mat3& r, int row) {
  return fmt("%+.3f", r[0][row]) + " " + fmt("%+.3f", r[1][row]) + " " + fmt("%+.3f", r[2][row]);
}

// A sentence broken at spaces into lines of at most kHudColumns characters; the lines after the
// first are indented.
void add_wrapped(HudBlock& b, const std::string& text, glm::vec4 color) {
  for (const std::string& line : wrap_words(text, kHudColumns, "  ")) add_line(b, line, color);
}

const char* gimbal_word(int k) { return k == 0 ? "outer " : k == 1 ? "middle" : "inner "; }

std::string lock_bar(double measure) {
  const int filled = static_cast<int>(std::lround(measure * 10.0));
  return "[" + std::string(static_cast<size_t>(filled), '#') +
         std::string(static_cast<size_t>(10 - filled), '.') + "]";
}

std::string vec(const glm::vec3& v) { return direction_text(v); }

// q on two lines, the second under the first's "w=" (`head`: "q  ", "dq ", or none).
void add_quaternion_lines(HudBlock& b, const glm::quat& q, const std::string& head,
                          const glm::vec4& color = palette::kText) {
  add_line(b, head + "w=" + fmt("%.3f", q.w) + " x=" + fmt("%.3f", q.x), color);
  add_line(b, std::string(head.size(), ' ') + "y=" + fmt("%.3f", q.y) + " z=" + fmt("%.3f", q.z),
           color);
}

void add_orientation(HudBlock& b, const DemoState& s, Mode shown) {
  add_quaternion_lines(b, s.orientation_quat_in(shown), "q  ");
  const glm::mat3 r = s.orientation_in(shown);
  add_line(b, "R  " + matrix_row(r, 0));
  add_line(b, "   " + matrix_row(r, 1));
  add_line(b, "   " + matrix_row(r, 2));
}

void add_angles(HudBlock& b, const DemoState& s, bool compact) {
  const char* names = "abc";
  for (int k = 0; k < 3; ++k) {
    const Axis a = s.order.axes[k];
    add_line(b,
             (compact ? std::string() : std::string(gimbal_word(k)) + " ") + axis_letter(a) + "  " +
                 names[k] + " = " + fmt("%7.1f", s.angles[k]) + "\xc2\xb0",
             palette::axis(a));
  }
}

// ---- The rate gain beside the lock bar, while a plot shows (app/verbs/verbs_motion.cpp) ----
// The most gimbal rate a 1 deg/s turn of the body can need here (core/rate_map.h).
void add_gain(HudBlock& b, const DemoState& s, bool compact, bool near) {
  const glm::vec4 colour = near ? palette::kLock : palette::kText;
  if (const auto none = no_gain_claim(s.order, s.angles, compact)) {
    add_wrapped(b, *none, colour);
    return;
  }
  const double gain = rate_gain(*rate_map(s.order, s.angles));
  add_line(b, "gain x " + fmt(gain < 100.0 ? "%.2f" : "%.0f", gain), colour);
  if (!compact) add_line(b, "  gimbal \xc2\xb0/s per 1\xc2\xb0/s turn", palette::kDim);
}
// What an interpolation in progress does to the stack or to the quaternion: "angle lerp  t =
// 0.50", "nlerp long  t = 0.50", "re-solved: slerp  t = 0.50".
std::string interpolation_line(const Animation& a, bool stack) {
  const MotionPlan& p = a.plan;
  std::string what = "angle lerp";
  if (p.method != InterpMethod::Euler && (!stack || p.resolve_stack))
    what = std::string(stack ? "re-solved: " : "") + method_name(p.method) +
           (p.way == Way::Long ? " long" : "");
  return what + "  t = " + fmt("%.2f", a.fraction());
}
// ---- end of the rate gain block ----

// The lock bar; near lock, which axes line up and the direction the gimbals can hardly turn
// about; at lock, that no gimbal turns about it.
void add_lock(HudBlock& b, const DemoState& s, bool compact) {
  const EulerOrder& o = s.order;
  const LockInfo lock = lock_info(o, s.angles);
  add_line(b, "lock " + fmt("%.3f", lock.measure) + " " + lock_bar(lock.measure),
           lock.near ? palette::kLock : palette::kText);
  if (s.plot != PlotKind::Off) add_gain(b, s, compact, lock.near);
  if (const auto claim = lock_claim(o, s.angles, compact)) add_wrapped(b, *claim, palette::kLock);
}

}  // namespace

glm::dquat as_printed(const glm::dquat& q) {
  // Below 4e-4 both q and this print as w = 0.000 and a turn of 180.0 degrees; w > 0 keeps
  // axis_angle's axis along q's x, y, z (at w = 0 it would take a canonical sign instead).
  if (std::fabs(q.w) >= 4e-4) return q;
  return glm::normalize(glm::dquat(std::max(std::fabs(q.w), 1e-9), q.x, q.y, q.z));
}

namespace {

void add_axis_angle(HudBlock& b, const DemoState& s, Mode shown) {
  const AxisAngle aa = axis_angle(glm::dquat(axis_angle_rotation(s, shown)));
  const std::string text = axis_angle_claim(aa.axis, aa.degrees);
  // A drifted matrix is no rotation and has no axis and angle of its own: say whose they are.
  // Its q too: the quaternion of a drifted matrix is no unit one, and its angle is not this one.
  if (shown == Mode::Matrix && !is_rotation(s.matrix.r())) {
    add_line(b, "not a rotation; nearest rotation:", palette::kLock);
    add_quaternion_lines(b, axis_angle_rotation(s, shown), "  q  ", palette::kDim);
    add_line(b, "  " + text, palette::kDim);
    return;
  }
  add_line(b, text);
}

void add_euler(HudBlock& b, const DemoState& s, bool compact) {
  const EulerOrder& o = s.order;
  if (compact) {
    add_line(b, "EULER  " + o.name());
    add_angles(b, s, true);
    add_lock(b, s, true);
    return;
  }
  add_line(b, "EULER GIMBALS  " + o.name());
  const auto lower = [](Axis a) { return static_cast<char>(axis_letter(a) - 'A' + 'a'); };
  add_line(b, std::string(o.is_proper() ? "proper Euler" : "Tait-Bryan") + ", intrinsic:",
           palette::kDim);
  add_line(b,
           std::string("R = R") + lower(o.axes[0]) + "(a) R" + lower(o.axes[1]) + "(b) R" +
               lower(o.axes[2]) + "(c)",
           palette::kDim);
  add_line(b, "outer turns first", palette::kDim);
  add_angles(b, s, false);
  add_lock(b, s, false);
  add_orientation(b, s, Mode::Euler);
  // Each of these appears only when its flag is on.
  if (s.mode == Mode::Split && s.follow)
    add_wrapped(b, "follows the quaternion: the angles it needs", palette::kDim);
  if (s.animation && s.animation->kind == Animation::Kind::Interpolate)
    add_line(b, interpolation_line(*s.animation, true), palette::kTrailStack);
  if (s.trail) add_line(b, "trail: the stack's nose", palette::kTrailStack);
}

const char* frame_rule(const DemoState& s, const char* global, const char* local) {
  return s.frame == Frame::Global ? global : local;
}

void add_quaternion(HudBlock& b, const DemoState& s, bool compact) {
  const char* rule = frame_rule(s, "q <- dq q", "q <- q dq");
  if (compact) {
    add_line(b, std::string("QUATERNION  ") + frame_name(s.frame));
    add_quaternion_lines(b, s.orientation_quat_in(Mode::Quaternion), "");
    add_line(b, "|q| = " + fmt("%.7f", s.quat.length()));
    return;
  }
  add_line(b, "ACCUMULATED QUATERNION");
  add_line(b, std::string("frame ") + frame_name(s.frame) + "  " + rule, palette::kDim);
  add_orientation(b, s, Mode::Quaternion);
  add_axis_angle(b, s, Mode::Quaternion);
  add_line(b, "|q| = " + fmt("%.7f", s.quat.length()));
  add_line(b,
           std::string("renormalise ") + (s.quat.renormalise_enabled() ? "on" : "off") +
               "  count " + std::to_string(s.quat.renormalisations()),
           s.quat.renormalise_enabled() ? palette::kText : palette::kLock);
  if (s.animation && s.animation->kind == Animation::Kind::Interpolate)
    add_line(b, interpolation_line(*s.animation, false), palette::kTrailModel);
  if (s.trail) add_line(b, "trail: the quaternion's nose", palette::kTrailModel);
}

// What drift did to the columns (the body axes): their lengths (1 in a rotation) and the angles
// between them (90 degrees), with the white rings that mark unit length on the drawn axes.
void add_drift_shape(HudBlock& b, const glm::mat3& r) {
  const auto len = [&](int k) { return static_cast<double>(glm::length(r[k])); };
  const auto angle = [&](int i, int j) {
    const double c = glm::dot(r[i], r[j]) / (glm::length(r[i]) * glm::length(r[j]));
    return glm::degrees(std::acos(std::clamp(c, -1.0, 1.0)));
  };
  add_line(b, "lengths x " + fmt("%.3f", len(0)) + " y " + fmt("%.3f", len(1)) + " z " +
                  fmt("%.3f", len(2)));
  std::string angles;
  for (const char* f : {"%.1f", "%.0f"}) {  // one decimal where the line fits the panel
    angles = "angles yz " + fmt(f, angle(1, 2)) + "\xc2\xb0 zx " + fmt(f, angle(2, 0)) +
             "\xc2\xb0 xy " + fmt(f, angle(0, 1)) + "\xc2\xb0";
    if (angles.size() - 3 <= kHudWidestLine) break;  // three degree signs: 2 bytes, 1 letter each
  }
  add_line(b, angles);
  add_line(b, "white rings: where length 1 ends", palette::kDim);
}

void add_matrix(HudBlock& b, const DemoState& s, bool compact) {
  const glm::mat3 r = s.orientation_in(Mode::Matrix);
  add_line(b, compact ? std::string("MATRIX  ") + frame_name(s.frame) : "ACCUMULATED MATRIX");
  if (!compact) {
    add_line(b,
             std::string("float 3x3, ") + frame_name(s.frame) + "  " +
                 frame_rule(s, "R <- dR R", "R <- R dR"),
             palette::kDim);
    // A drifted matrix's q goes with its nearest rotation (add_axis_angle).
    if (is_rotation(r)) add_quaternion_lines(b, s.orientation_quat_in(Mode::Matrix), "q  ");
  }
  for (int row = 0; row < 3; ++row) add_line(b, (row ? "   " : "R  ") + matrix_row(r, row));
  if (!compact) add_axis_angle(b, s, Mode::Matrix);
  const float err = s.matrix.orthonormality_error();
  char e[32];
  std::snprintf(e, sizeof e, "%.2e", static_cast<double>(err));  // small errors are the point
  add_line(b, std::string("||RtR - I|| = ") + e, err > 1e-3f ? palette::kLock : palette::kText);
  add_line(b, "det R = " + fmt("%.6f", s.matrix.det()));
  if (!compact && !is_rotation(r)) add_drift_shape(b, r);
  // The exaggeration is always labelled, compact or not: the drift shown is not float's own.
  if (s.matrix.exaggerate_bits() > 0)
    add_wrapped(b,
                "DRIFT EXAGGERATED: " + std::to_string(s.matrix.exaggerate_bits()) +
                    " mantissa bits (float: 24)",
                palette::kLock);
  if (compact) return;
  add_line(b,
           std::string("re-orthonormalise ") + (s.matrix.orthonormalise_enabled() ? "on" : "off"));
  if (s.trail) add_line(b, "trail: the matrix's nose", palette::kTrailModel);
}

// "0.707 + 0.707i", "2.000 - 1.000i"
std::string complex_text(const Complex& z) {
  return fmt("%.3f", z.real()) + (z.imag() < 0 ? " - " : " + ") + fmt("%.3f", std::fabs(z.imag())) +
         "i";
}

void add_complex(HudBlock& b, const DemoState& s, bool compact) {
  add_line(b, "COMPLEX PLANE");
  add_line(b, "z = " + complex_text(s.z));
  add_line(b, "|z| = " + fmt("%.3f", complex_length(s.z)) + "  arg " +
                  fmt("%.1f", complex_angle_deg(s.z)) + "\xc2\xb0");
  if (!compact) {
    const glm::dmat2 m = complex_matrix(s.z);
    add_line(b, "as a 2x2 matrix [a -b; b a]:", palette::kDim);
    for (int row = 0; row < 2; ++row)
      add_line(b, "  " + fmt("%+.3f", m[0][row]) + " " + fmt("%+.3f", m[1][row]));
  }
  if (!s.z_factor) return;
  // The last product: magnitudes multiply, angles add.
  const Complex& w = *s.z_factor;
  add_line(b, "times w = " + complex_text(w), palette::kTrailModel);
  add_line(b,
           "|z| " + fmt("%.3f", complex_length(s.z_before)) + " x " +
               fmt("%.3f", complex_length(w)) + " = " + fmt("%.3f", complex_length(s.z)),
           palette::kTrailModel);
  add_wrapped(
      b,
      angles_add_claim(complex_angle_deg(s.z_before), complex_angle_deg(w), complex_angle_deg(s.z)),
      palette::kTrailModel);
}

}  // namespace

glm::quat axis_angle_rotation(const DemoState& s, Mode shown) {
  if (shown == Mode::Matrix && !is_rotation(s.matrix.r()))
    return glm::quat(glm::quat_cast(nearest_rotation(glm::dmat3(s.matrix.r()))));
  return glm::quat(as_printed(glm::dquat(s.orientation_quat_in(shown))));
}

HudBlock hud_vector(const DemoState& s, float size_px) {
  HudBlock b;
  b.anchor = Anchor::TopRight;
  b.size_px = size_px;
  if (!s.vector) return b;
  const glm::quat qf = s.orientation_quat();
  const SandwichSteps st = sandwich_steps(glm::dquat(qf.w, qf.x, qf.y, qf.z), *s.vector);
  const auto q_lines = [&](const std::string& head, const glm::dquat& q, glm::vec4 color) {
    add_line(b, head + "w=" + fmt("%.3f", q.w) + " x=" + fmt("%.3f", q.x), color);
    add_line(b, std::string(head.size(), ' ') + "y=" + fmt("%.3f", q.y) + " z=" + fmt("%.3f", q.z),
             color);
  };
  add_line(b, "v' = q v q\xe2\x81\xbb\xc2\xb9");
  q_lines("q  ", st.q, palette::kText);
  q_lines("v  ", st.pure, palette::kText);
  // As bright as the rest: scene 9's caption points at these rows and their note.
  q_lines("qv ", st.qv, palette::kText);
  // Under the qv rows, about as wide as they are ("qv w=-0.707 x=0.707"), so that the panel
  // keeps the HUD's size in its share of the width.
  constexpr size_t kQvColumns = 20;
  for (const std::string& line : wrap_words(qv_note(st.qv), kQvColumns, "  "))
    add_line(b, line, palette::kText);
  q_lines("v' ", st.result, palette::kTrailModel);
  return b;
}

HudBlock hud_forms(const DemoState& s, float size_px) {
  HudBlock b;
  b.anchor = Anchor::TopRight;
  b.size_px = size_px;
  const glm::quat qf = s.orientation_quat();
  const glm::dquat q(qf.w, qf.x, qf.y, qf.z);
  add_line(b, "FOUR FORMS  " + s.order.name());
  const EulerSolutions e = euler_solutions(s.order, q);
  for (size_t i = 0; i < e.angles.size(); ++i)
    add_line(b, std::string(i ? "or " : "   ") + "a " + fmt("%.1f", e.angles[i][0]) + " b " +
                    fmt("%.1f", e.angles[i][1]) + " c " + fmt("%.1f", e.angles[i][2]));
  if (e.lock) add_wrapped(b, describe_lock(s.order, *e.lock), palette::kLock);
  const AxisAngle aa = axis_angle(as_printed(q));
  add_line(b, "axis " + vec(glm::vec3(aa.axis)));
  add_line(b, "angle " + fmt("%.1f", aa.degrees) + "\xc2\xb0");
  add_orientation(b, s, s.mode == Mode::Split ? Mode::Quaternion : s.mode);
  return b;
}

// The drag in progress (or the last one): the ring's turn, or the arcball's dq and its angle.
void add_drag(HudBlock& b, const DemoState& s, bool compact) {
  const Drag& d = *s.drag;
  const std::string head = d.active ? "drag " : "last drag ";
  if (d.ring) {
    const int k = static_cast<int>(*d.ring);
    add_line(b, head + gimbal_word(k) + " ring " + fmt("%+.1f", d.ring_degrees) + "\xc2\xb0",
             palette::axis(s.order.axes[k]));
    return;
  }
  // No line wider than the quaternion panel's own ("axis (...) angle"): the HUD keeps about its
  // width when a drag begins, so the stage does not move far under the hand.
  const AxisAngle aa = axis_angle(d.dq);
  const std::string turn = head + "arcball " + fmt("%.1f", aa.degrees) + "\xc2\xb0";
  if (compact) {
    add_line(b, turn);
    return;
  }
  add_line(b, turn + (d.mode == Mode::Euler || s.frame == Frame::Global ? " world" : " body"));
  add_quaternion_lines(b, glm::quat(d.dq), "dq ");
  add_line(b, "   about " + vec(glm::vec3(aa.axis)));
}

HudBlock hud_main(const DemoState& s, Mode shown, float size_px, bool compact) {
  HudBlock b;
  b.anchor = Anchor::TopLeft;
  b.size_px = size_px;
  switch (shown) {
    case Mode::Euler: add_euler(b, s, compact); break;
    case Mode::Quaternion: add_quaternion(b, s, compact); break;
    case Mode::Matrix: add_matrix(b, s, compact); break;
    case Mode::Complex: add_complex(b, s, compact); break;
    case Mode::Split: break;  // two views, each built as euler or quaternion (frame_builder)
  }
  if (s.drag && s.drag->mode == shown) add_drag(b, s, compact);
  if (!s.note.empty()) add_wrapped(b, s.note, palette::kLock);
  return b;
}

}  // namespace gd
