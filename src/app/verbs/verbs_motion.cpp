// Verbs about motion and its plots: a spin at a steady angular velocity, q and -q, and the strip
// chart of the angles, their rates or the angular speed.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/scenes/animation.h"
#include "app/state/drag.h"
#include "app/verbs/verb_args.h"
#include "app/verbs/verbs.h"
#include "core/axis_angle.h"
#include "core/double_cover.h"

namespace gd::verbs {

namespace {

// Four turns a second: faster, a tick's step (1/60 s) would be too coarse to solve the stack
// continuously from.
constexpr double kMaxSpinRate = 1440.0;
constexpr const char* kSpinUsage =
    "spin x|y|z DEG_PER_S SECONDS or spin axis X Y Z DEG_PER_S SECONDS";

std::string parse_rate(std::string_view w, double& out) {
  const auto d = parse_number(w, kMaxSpinRate);
  if (!d)
    return "bad rate " + quoted(w) +
           ": expected degrees per second, a number from -1440 to 1440 (four turns a second)";
  out = *d;
  return {};
}

// The axis of `spin axis X Y Z`, made unit; a zero axis is the problem core/axis_angle names.
std::string parse_spin_axis(const Verb::Words& a, glm::dvec3& out) {
  if (auto e = parse_vec3(a, 1, kMaxDegrees, "bad spin axis component ", "a number up to 1e6", out);
      !e.empty())
    return e;
  const Checked<glm::dquat> q = axis_angle_quat(out, 1.0);
  if (!q) return "'spin axis': " + q.error;
  const double big = std::max({std::fabs(out.x), std::fabs(out.y), std::fabs(out.z)});
  out = glm::normalize(out / big);  // scaled first: tiny or huge components normalise exactly
  return {};
}

std::string parse_spin(const Verb::Words& a, std::string_view, Command& c) {
  const bool general = !a.empty() && a[0] == "axis";
  if (a.size() != (general ? 6u : 3u))
    return "'spin' takes 3 arguments, or 6 after 'axis' (" + std::string(kSpinUsage) + "), got " +
           std::to_string(a.size());
  if (general) {
    if (auto e = parse_spin_axis(a, c.vec); !e.empty()) return e;
  } else {
    Axis axis = Axis::X;
    if (auto e = parse_axis_word(a[0], axis); !e.empty()) return e + " (or 'axis X Y Z')";
    c.vec = glm::dvec3(0.0);
    c.vec[static_cast<int>(axis)] = 1.0;
  }
  if (auto e = parse_rate(a[a.size() - 2], c.degrees); !e.empty()) return e;
  return parse_seconds(a.back(), "spin", c.seconds);
}

// c.degrees is the rate in deg/s.
void apply_spin(DemoState& s, const Command& c) {
  start_spin(s, c.vec, c.degrees * c.seconds, c.seconds);
}

// c.values: X0 Y0 X1 Y1, each in 0..1 of the 3D view; c.seconds: 0 for at once.
std::string parse_drag(const Verb::Words& a, std::string_view, Command& c) {
  if (a.size() != 4 && a.size() != 5)
    return "'drag' takes 4 or 5 arguments (drag X0 Y0 X1 Y1 [SECONDS]), got " +
           std::to_string(a.size());
  c.values.clear();
  for (size_t i = 0; i < 4; ++i) {
    const auto v = parse_number(a[i], 1.0);
    if (!v || *v < 0.0)
      return "bad drag point " + quoted(a[i]) +
             ": expected a number from 0 to 1 (a fraction of the 3D view, x right, y down)";
    c.values.push_back(*v);
  }
  c.seconds = 0.0;
  if (a.size() == 5) return parse_seconds(a[4], "drag", c.seconds);
  return {};
}

// c.step: 0 the whole drag (a script line); the mouse's press, move and release (keymap.h).
void apply_drag(DemoState& s, const Command& c) {
  const glm::dvec2 at =
      c.values.size() >= 2 ? glm::dvec2(c.values[0], c.values[1]) : glm::dvec2(0.5);
  switch (static_cast<GrabStep>(c.step)) {
    case GrabStep::Whole: start_drag(s, at, {c.values[2], c.values[3]}, c.seconds); return;
    case GrabStep::Press: begin_drag(s, at); return;
    case GrabStep::Move: drag_to(s, at); return;
    case GrabStep::Release: end_drag(s); return;
  }
}

// With follow on, split view's stack is solved from the quaternion after every command, so a
// drag of the stack would be undone at once: it is refused, saying so.
std::string check_drag(const DemoState& s, const Command&) {
  if (s.mode == Mode::Split && s.follow)
    return "follow is on: the stack follows the quaternion, so it cannot be dragged (F or "
           "'follow off' first)";
  return {};
}

std::string parse_hover(const Verb::Words& a, std::string_view, Command& c) {
  c.values.clear();
  if (a.size() == 1 && a[0] == "off") return {};
  if (a.size() != 2)
    return "'hover' takes X Y (0 to 1 of the 3D view) or off, got " + std::to_string(a.size()) +
           " arguments";
  for (size_t i = 0; i < 2; ++i) {
    const auto v = parse_number(a[i], 1.0);
    if (!v || *v < 0.0)
      return "bad hover point " + quoted(a[i]) +
             ": expected a number from 0 to 1 (a fraction of the 3D view, x right, y down)";
    c.values.push_back(*v);
  }
  return {};
}

void apply_hover(DemoState& s, const Command& c) {
  if (s.drag && s.drag->active) return;  // the dragged ring stays highlighted
  if (c.values.size() != 2) s.hover.reset();
  else s.hover = ring_at(s, {c.values[0], c.values[1]});
}

std::string parse_negate(const Verb::Words& a, std::string_view, Command&) {
  return expect_args("negate", 0, a, "negate");
}

std::string quat_text(const glm::quat& q) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "w=%.3f x=%.3f y=%.3f z=%.3f", static_cast<double>(q.w),
                static_cast<double>(q.x), static_cast<double>(q.y), static_cast<double>(q.z));
  return buf;
}

void apply_negate(DemoState& s, const Command&) {
  const glm::quat before = s.quat.q();
  s.quat.set(negated(before));
  s.note =
      "-q: every component negated, the same rotation (R unchanged); q was " + quat_text(before);
}

constexpr PlotKind kPlotCycle[] = {PlotKind::Off, PlotKind::Angles, PlotKind::Rates,
                                   PlotKind::Speed};

// c.count: the kind; c.step: +1 for the next one instead.
std::string parse_plot(const Verb::Words& a, std::string_view, Command& c) {
  if (auto e = expect_args("plot", 1, a, "plot angles|rates|speed|off|next"); !e.empty()) return e;
  if (a[0] == "next") {
    c.step = 1;
    return {};
  }
  for (PlotKind k : kPlotCycle) {
    if (a[0] == plot_name(k)) {
      c.count = static_cast<std::uint64_t>(k);
      return {};
    }
  }
  return "bad plot " + quoted(a[0]) + ": expected angles, rates, speed or off (or next)";
}

void apply_plot(DemoState& s, const Command& c) {
  if (c.step == 0) {
    s.plot = static_cast<PlotKind>(c.count);
    return;
  }
  const int n = static_cast<int>(std::size(kPlotCycle));
  s.plot = kPlotCycle[(static_cast<int>(s.plot) + 1) % n];
}

std::string says_plot(const DemoState& s) { return std::string("plot: ") + plot_name(s.plot); }

}  // namespace

const std::vector<Verb>& motion() {
  static const std::vector<Verb> rows = {
      state_verb("spin", "x|y|z DEG_PER_S SECONDS or axis X Y Z DEG_PER_S SECONDS",
                 "turn the body at a steady angular velocity in the current frame; the stack is "
                 "re-solved every tick (continuously)",
                 parse_spin, apply_spin)
          .moving(),
      state_verb("drag", "X0 Y0 X1 Y1 [SECONDS]",
                 "the mouse's left drag, in 0..1 of the 3D view (x right, y down): on a ring "
                 "turns that gimbal, elsewhere the arcball turns the body",
                 parse_drag, apply_drag)
          .moving()
          .only_in(mode_bit(Mode::Euler) | mode_bit(Mode::Quaternion) | mode_bit(Mode::Matrix) |
                       mode_bit(Mode::Split),
                   "grabs the stack, the quaternion or the matrix, drawn in euler, quaternion "
                   "and matrix modes (split view: the stack half)",
                   "use 'mode euler' or 'mode quaternion' first")
          .checked(check_drag),
      state_verb("hover", "X Y|off",
                 "highlight the ring under a point of the 3D view (the mouse's hover; euler "
                 "mode, split view's stack half)",
                 parse_hover, apply_hover),
      state_verb("negate", "",
                 "replace q with -q: every component negated, the same rotation (double cover)",
                 parse_negate, apply_negate)
          .moving()
          .only_in(mode_bit(Mode::Quaternion) | mode_bit(Mode::Split),
                   "negates the accumulated quaternion, which exists in quaternion mode and "
                   "split view"),
      state_verb("plot", "angles|rates|speed|off|next",
                 "strip chart of the last 10 s: the stack's angles, their rates (deg/s), or the "
                 "angular speed (deg/s)",
                 parse_plot, apply_plot)
          .saying(says_plot),
  };
  return rows;
}

}  // namespace gd::verbs
