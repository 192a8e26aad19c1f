// What DemoState holds for the motion plots and the timed motions of app/verbs/verbs_motion.cpp:
// the recent history the strip chart draws (app/state/plot_history.h), how an interpolation moves,
// and the record of the last one for --print-state.
#pragma once

#include <deque>
#include <limits>
#include <optional>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/euler.h"
#include "core/interpolation.h"

namespace gd {

// `plot angles|rates|speed|off`: which strip chart shows.
enum class PlotKind { Off, Angles, Rates, Speed };
const char* plot_name(PlotKind k);  // "off", "angles", "rates", "speed"

// The strip chart shows this much script time, the history holds it.
constexpr int kPlotSeconds = 10;

// The state at one tick, as the plots need it.
struct PlotSample {
  long long tick = 0;
  // The stack's angles (euler and split modes), or the orientation read back as the angles
  // nearest the previous sample's (quaternion and matrix modes); each in (-180, 180].
  EulerAngles angles{0.0};
  // deg/s since the previous sample; NaN where the sample does not join it (the first one, or a
  // command that set the state at once).
  glm::dvec3 rates{std::numeric_limits<double>::quiet_NaN()};
  double speed_stack = std::numeric_limits<double>::quiet_NaN();  // the stack's body, deg/s
  double speed_body = std::numeric_limits<double>::quiet_NaN();   // the current orientation
  glm::dquat q_stack{1.0, 0.0, 0.0, 0.0}, q_body{1.0, 0.0, 0.0, 0.0};
  bool near = false;    // the angles are near lock (lock_info)
  bool joined = false;  // continuous with the previous sample
};

struct PlotHistory {
  long long now = 0;               // ticks of script time since the history started
  std::deque<PlotSample> samples;  // oldest first, tick <= now; about kPlotSeconds of them
};

// How `interpolate` moves the current orientation: slerp or nlerp along a quaternion path
// (short or long way), or the Euler-angle lerp.
enum class InterpMethod { Slerp, Nlerp, Euler };
const char* method_name(InterpMethod m);  // "slerp", "nlerp", "euler"

// What a spin or an interpolation follows, fixed when it starts (ticks are computed from it).
struct MotionPlan {
  glm::dvec3 axis{1.0, 0.0, 0.0};  // spin: unit axis, in the animation's frame
  InterpMethod method = InterpMethod::Slerp;
  Way way = Way::Short;
  QuatPath path;               // slerp, nlerp: from the start's quaternion, that way
  EulerAngles lerp_from{0.0};  // the Euler lerp's start (the orientation read as angles)
  bool resolve_stack = false;  // the stack is re-solved from the orientation every tick
};

// --print-state's last_interpolation: the method the current orientation followed, its way
// (none for the Euler lerp) and the total angle the body turns, degrees.
struct LastInterpolation {
  InterpMethod method = InterpMethod::Slerp;
  std::optional<Way> way;
  double angle_deg = 0.0;
};

}  // namespace gd
