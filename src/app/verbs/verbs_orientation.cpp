// Verbs that change the orientation or how it is stored: model, order, frame, the stack's angles,
// accumulated rotations and their cures.
#include <algorithm>

#include "app/state/motion.h"
#include "app/state/plot_history.h"
#include "app/verbs/verb_args.h"
#include "app/verbs/verbs.h"
#include "core/angles.h"

namespace gd::verbs {

namespace {

constexpr ModeSet kStackModes = mode_bit(Mode::Euler) | mode_bit(Mode::Split);
constexpr ModeSet kAccumulatingModes =
    mode_bit(Mode::Quaternion) | mode_bit(Mode::Matrix) | mode_bit(Mode::Split);
constexpr const char* kStackWhy = "sets the gimbal stack, which exists in euler mode";
constexpr const char* kAccumulatingWhy = "accumulates in quaternion and matrix modes";
constexpr const char* kAccumulatingInstead = "turn euler";  // what does it to a stack

std::string parse_mode(const Verb::Words& a, std::string_view, Command& c) {
  if (auto e = expect_args("mode", 1, a, "mode euler|quaternion|matrix"); !e.empty()) return e;
  if (a[0] == "next" || a[0] == "previous") {
    c.step = a[0] == "next" ? 1 : -1;
    return {};
  }
  for (Mode m : {Mode::Euler, Mode::Quaternion, Mode::Matrix, Mode::Split, Mode::Complex}) {
    if (a[0] == mode_name(m)) {
      c.mode = m;
      return {};
    }
  }
  return "bad mode " + quoted(a[0]) +
         ": expected euler, quaternion or matrix (or split, complex, next, previous)";
}

Mode mode_of(const Command& c, Mode current) {
  if (c.step == 0) return c.mode;
  constexpr int kModes = 5;  // euler, quaternion, matrix, split, complex: the order M cycles
  return static_cast<Mode>((static_cast<int>(current) + c.step + kModes) % kModes);
}

void apply_mode(DemoState& s, const Command& c) {
  const Mode to = mode_of(c, s.mode);
  if (to == s.mode) return;
  s.drag.reset();  // its arc and numbers belong to the model it turned
  // Switching keeps the aircraft where it is: the new model starts from the old orientation.
  // Split holds both a stack and a quaternion, so leaving it needs no conversion.
  if (s.mode == Mode::Euler) {
    s.quat.set(euler_quat(s.order, s.angles));
    s.matrix.set(euler_matrix(s.order, s.angles));
  } else if ((to == Mode::Euler || to == Mode::Split) && s.mode != Mode::Split) {
    s.angles = s.display_angles();
  }
  s.mode = to;
}

std::string parse_order_verb(const Verb::Words& a, std::string_view, Command& c) {
  if (auto e = expect_args("order", 1, a, "order XYZ|XZY|...|ZYZ"); !e.empty()) return e;
  if (a[0] == "next" || a[0] == "previous") {
    c.step = a[0] == "next" ? 1 : -1;
    return {};
  }
  const auto o = parse_order(a[0]);
  if (!o)
    return "bad order " + quoted(a[0]) +
           ": expected one of XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ (or next, previous)";
  c.order = *o;
  return {};
}

void apply_order(DemoState& s, const Command& c) {
  // The angles stay: the same three angles in another order are another orientation.
  if (c.step == 0) {
    s.order = c.order;
    return;
  }
  const auto& all = all_orders();
  const auto n = static_cast<long>(all.size());
  const long i = std::find(all.begin(), all.end(), s.order) - all.begin();
  s.order = all[static_cast<size_t>((i + c.step + n) % n)];
}

std::string parse_frame_verb(const Verb::Words& a, std::string_view, Command& c) {
  if (auto e = expect_args("frame", 1, a, "frame global|local|world|body"); !e.empty()) return e;
  if (a[0] == "toggle") {
    c.sw = Switch::Toggle;
    return {};
  }
  const auto f = parse_frame(a[0]);
  if (!f)
    return "bad frame " + quoted(a[0]) + ": expected global or local, world or body (or toggle)";
  c.frame = *f;
  return {};
}

void apply_frame(DemoState& s, const Command& c) {
  if (c.sw != Switch::Toggle) s.frame = c.frame;
  else s.frame = s.frame == Frame::Global ? Frame::Local : Frame::Global;
}

std::string parse_euler(const Verb::Words& a, std::string_view, Command& c) {
  if (auto e = expect_args("euler", 3, a, "euler OUTER MIDDLE INNER in degrees"); !e.empty())
    return e;
  return parse_angles(a, 0, c.vec);
}

void apply_euler(DemoState& s, const Command& c) {
  for (int k = 0; k < 3; ++k) s.angles[k] = wrap_deg(c.vec[k]);
}

std::string parse_turn(const Verb::Words& a, std::string_view, Command& c) {
  if (auto e = expect_args("turn", 2, a, "turn outer|middle|inner DEGREES"); !e.empty()) return e;
  if (a[0] == "outer") c.gimbal = Gimbal::Outer;
  else if (a[0] == "middle") c.gimbal = Gimbal::Middle;
  else if (a[0] == "inner") c.gimbal = Gimbal::Inner;
  else return "bad gimbal " + quoted(a[0]) + ": expected outer, middle or inner";
  return parse_degrees(a[1], c.degrees);
}

void apply_turn(DemoState& s, const Command& c) {
  const int k = static_cast<int>(c.gimbal);
  s.angles[k] = wrap_deg(s.angles[k] + c.degrees);
}

// rotate and nudge: an axis and degrees.
std::string parse_axis_turn(const char* name, const Verb::Words& a, Command& c) {
  if (auto e = expect_args(name, 2, a, std::string(name) + " x|y|z DEGREES"); !e.empty()) return e;
  if (auto e = parse_axis_word(a[0], c.axis); !e.empty()) return e;
  return parse_degrees(a[1], c.degrees);
}

// rotate x|y|z D, or rotate axis X Y Z D about any axis (normalised; a zero axis is an error).
std::string parse_rotate(const Verb::Words& a, std::string_view, Command& c) {
  if (a.empty() || a[0] != "axis") return parse_axis_turn("rotate", a, c);
  if (auto e = expect_args("rotate axis", 5, a, "rotate axis X Y Z DEGREES"); !e.empty()) return e;
  if (auto e = parse_vec3(a, 1, 1e6, "bad axis component ", "a number", c.vec); !e.empty())
    return e;
  const double length = glm::length(c.vec);
  if (!(length > 1e-12)) return "'rotate axis' needs an axis: (0, 0, 0) has no direction";
  c.vec /= length;
  c.any_axis = true;
  return parse_degrees(a[4], c.degrees);
}

void apply_rotate(DemoState& s, const Command& c) {
  if (c.any_axis) rotate_models(s, c.vec, c.degrees, s.frame, c.count);
  else rotate_models(s, c.axis, c.degrees, s.frame, c.count);
}

// `repeat N rotate ...` is a rotate command with a count.
std::string parse_repeat(const Verb::Words& a, std::string_view, Command& c) {
  if (a.empty()) return "'repeat' needs a count and a rotate command: repeat N rotate x 1";
  const auto n = parse_count(a[0]);
  if (!n || *n < 1 || *n > kMaxRepeat)
    return "bad repeat count " + quoted(a[0]) + ": expected a whole number from 1 to " +
           std::to_string(kMaxRepeat);
  if (a.size() < 2 || a[1] != "rotate")
    return "'repeat' repeats only 'rotate': repeat N rotate x|y|z DEGREES";
  c.verb = find_verb("rotate");
  c.count = *n;
  return parse_rotate(Verb::Words(a.begin() + 2, a.end()), {}, c);
}

std::string parse_nudge(const Verb::Words& a, std::string_view, Command& c) {
  return parse_axis_turn("nudge", a, c);
}

void apply_nudge(DemoState& s, const Command& c) {
  if (s.mode == Mode::Complex) {  // the turning keys turn z
    multiply_z(s, unit_complex(c.degrees));
    return;
  }
  const NudgeTarget t = nudge_target(s, c.axis);
  if (t.gimbal) {
    const int k = static_cast<int>(*t.gimbal);
    s.angles[k] = wrap_deg(s.angles[k] + c.degrees);
  } else if (t.stack) {
    s.note = no_gimbal_note(s.order, c.axis);
  }
  if (t.model) rotate_models(s, c.axis, c.degrees, s.frame, 1);
}

std::string parse_no_args(const char* name, const Verb::Words& a) {
  return expect_args(name, 0, a, name);
}

std::string parse_reset(const Verb::Words& a, std::string_view, Command&) {
  return parse_no_args("reset", a);
}

void apply_reset(DemoState& s, const Command&) {
  s.angles = EulerAngles(0.0);
  s.quat.reset();
  s.matrix.reset();
  s.drag.reset();
  clear_trails(s);
  clear_history(s);
}

// renormalise and orthonormalise: on|off|toggle|now.
std::string parse_cure(const Verb::Words& a, std::string_view, Command& c) {
  if (auto e = expect_args(c.name(), 1, a, "on|off"); !e.empty()) return e;
  return parse_switch(a[0], "now", "on or off (or toggle, now)", c.sw);
}

// The new state of a cure's switch; a cure switched on by hand (or `now`) applies at once, so the
// effect shows without a turn.
bool switch_cure(bool& enabled, Switch sw) {
  if (sw == Switch::On || sw == Switch::Off) enabled = sw == Switch::On;
  if (sw == Switch::Toggle) enabled = !enabled;
  return sw == Switch::Now || (sw == Switch::Toggle && enabled);
}

void apply_renormalise(DemoState& s, const Command& c) {
  bool on = s.quat.renormalise_enabled();
  if (switch_cure(on, c.sw)) s.quat.set(glm::normalize(s.quat.q()));
  s.quat.set_renormalise(on);
}

void apply_orthonormalise(DemoState& s, const Command& c) {
  bool on = s.matrix.orthonormalise_enabled();
  if (switch_cure(on, c.sw)) s.matrix.set(orthonormalise(s.matrix.r()));
  s.matrix.set_orthonormalise(on);
}

std::string parse_exaggerate(const Verb::Words& a, std::string_view, Command& c) {
  if (auto e = expect_args("exaggerate", 1, a, "exaggerate off|BITS"); !e.empty()) return e;
  c.count = 0;
  if (a[0] == "off") return {};
  const auto n = parse_count(a[0]);
  if (!n || *n < static_cast<std::uint64_t>(kMinExaggerateBits) ||
      *n > static_cast<std::uint64_t>(kMaxExaggerateBits))
    return "bad mantissa bits " + quoted(a[0]) + ": expected off or " +
           std::to_string(kMinExaggerateBits) + " to " + std::to_string(kMaxExaggerateBits);
  c.count = *n;
  return {};
}

void apply_exaggerate(DemoState& s, const Command& c) {
  s.matrix.set_exaggerate_bits(static_cast<int>(c.count));
}

std::string parse_follow(const Verb::Words& a, std::string_view, Command& c) {
  if (auto e = expect_args("follow", 1, a, "follow on|off|toggle"); !e.empty()) return e;
  return parse_switch(a[0], nullptr, "on|off|toggle", c.sw);
}

// A view setting, not a turn: a running animation goes on (and is followed from now on).
void apply_follow(DemoState& s, const Command& c) {
  s.follow = c.sw == Switch::Toggle ? !s.follow : c.sw == Switch::On;
  follow_quaternion(s);
  record_trail(s);
}

// What a switch key now does, and where it does nothing in this mode, why.
std::string used_by(const DemoState& s, ModeSet modes, const char* where) {
  return modes & mode_bit(s.mode) ? std::string() : std::string(" - used by ") + where;
}

std::string says_mode(const DemoState& s) { return std::string("mode: ") + mode_name(s.mode); }

std::string says_order(const DemoState& s) {
  return "order: " + s.order.name() + (s.order.is_proper() ? " (proper Euler)" : " (Tait-Bryan)");
}

std::string says_frame(const DemoState& s) {
  return std::string("frame: ") + frame_name(s.frame) +
         used_by(s, kAccumulatingModes, "quaternion and matrix modes");
}

std::string says_renormalise(const DemoState& s) {
  return std::string("renormalise: ") + (s.quat.renormalise_enabled() ? "on" : "off") +
         used_by(s, mode_bit(Mode::Quaternion) | mode_bit(Mode::Split), "quaternion mode");
}

std::string says_orthonormalise(const DemoState& s) {
  return std::string("re-orthonormalise: ") + (s.matrix.orthonormalise_enabled() ? "on" : "off") +
         used_by(s, mode_bit(Mode::Matrix), "matrix mode");
}

std::string says_follow(const DemoState& s) {
  return std::string("follow: ") + (s.follow ? "on" : "off") +
         used_by(s, mode_bit(Mode::Split), "split view");
}

}  // namespace

const std::vector<Verb>& orientation() {
  static const std::vector<Verb> rows = {
      state_verb("mode", "euler|quaternion|matrix|split|complex|next|previous",
                 "switch model (split: stack left, quaternion right; complex: numbers turning a "
                 "figure in the plane); the new one starts from the current orientation",
                 parse_mode, apply_mode)
          .moving()
          .changes_mode(mode_of)
          .saying(says_mode),
      state_verb("order", "XYZ|XZY|YXZ|YZX|ZXY|ZYX|XYX|XZX|YXY|YZY|ZXZ|ZYZ|next|previous",
                 "rotation order of the stack (the angles stay); next/previous cycle all 12",
                 parse_order_verb, apply_order)
          .moving()
          .saying(says_order),
      state_verb("frame", "global|local|world|body|toggle",
                 "frame of reference for rotate and nudge (world is global, body local)",
                 parse_frame_verb, apply_frame)
          .moving()
          .saying(says_frame),
      state_verb("euler", "OUTER MIDDLE INNER", "set the stack's angles, degrees", parse_euler,
                 apply_euler)
          .moving()
          .only_in(kStackModes, kStackWhy),
      state_verb("turn", "outer|middle|inner DEGREES", "add degrees to one gimbal", parse_turn,
                 apply_turn)
          .moving()
          .only_in(kStackModes, kStackWhy),
      state_verb("rotate", "x|y|z DEGREES or axis X Y Z DEGREES",
                 "accumulate a rotation in the current frame, about x, y, z or any axis "
                 "(quaternion and matrix both take it)",
                 parse_rotate, apply_rotate)
          .moving()
          .only_in(kAccumulatingModes, kAccumulatingWhy, kAccumulatingInstead),
      state_verb("repeat", "N rotate x|y|z DEGREES", "the same rotation N times (N up to 10^8)",
                 parse_repeat, apply_rotate)
          .moving()
          .only_in(kAccumulatingModes, kAccumulatingWhy, kAccumulatingInstead),
      state_verb("nudge", "x|y|z DEGREES",
                 "what a turning key does: euler turns the gimbal about that axis (the inner one "
                 "if the order names it twice); quaternion, matrix rotate in the frame; split both",
                 parse_nudge, apply_nudge)
          .moving(),
      state_verb("reset", "", "orientation back to identity (switches stay)", parse_reset,
                 apply_reset)
          .moving(),
      state_verb("renormalise", "on|off|toggle|now",
                 "quaternion renormalisation (on by default); now: once; toggled on: at once",
                 parse_cure, apply_renormalise)
          .moving()
          .saying(says_renormalise),
      state_verb("orthonormalise", "on|off|toggle|now",
                 "matrix re-orthonormalisation after every update (off by default); now: once",
                 parse_cure, apply_orthonormalise)
          .moving()
          .saying(says_orthonormalise),
      state_verb("exaggerate", "off|BITS",
                 "round every matrix product to BITS (4 to 23) mantissa bits; labelled on screen",
                 parse_exaggerate, apply_exaggerate)
          .moving(),
      state_verb("follow", "on|off|toggle",
                 "split view: the stack follows the quaternion (the wild swing near lock)",
                 parse_follow, apply_follow)
          .saying(says_follow),
  };
  return rows;
}

}  // namespace gd::verbs
