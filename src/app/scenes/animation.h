// Timed commands: `animate` spreads a turn, nudge or rotate over time, `interpolate` moves the
// stack (lerp of the angles) and the quaternion (slerp) to new angles. Script time advances in
// ticks (app/state/state.h); each tick is computed from the start, so the last one gives exactly
// the state the untimed command would have given.
#pragma once

#include <optional>
#include <string>

#include "app/verbs/command.h"

namespace gd {

// Script ticks for a duration (at least 1 for a timed command).
int ticks_for(double seconds);

// Starts spreading `inner` (turn, nudge, or [repeat N] rotate) over `seconds`.
void start_sweep(DemoState& s, const Command& inner, double seconds);
// Starts an interpolation to `to` (degrees) over `seconds`. The stack lerps its angles; the
// quaternion and the matrix follow `method` the chosen way (slerp or nlerp from the quaternion,
// or the Euler lerp from the orientation read as angles). Without a method: the Euler lerp in
// euler mode, slerp otherwise (the stack against slerp in split view). In euler mode a slerp or
// an nlerp re-solves the stack every tick instead (continuously: what the stack must do to
// follow it). Records last_interpolation. Precondition: interpolation_problem() is "".
void start_interpolation(DemoState& s, const EulerAngles& to, double seconds,
                         std::optional<InterpMethod> method = std::nullopt, Way way = Way::Short);
// Why that interpolation cannot run: the long way between two equal rotations, or "".
std::string interpolation_problem(const DemoState& s, const EulerAngles& to, Way way);

// Starts a spin: the body turns `degrees` about `axis` (unit; in the current frame) at a steady
// rate over `seconds`. The quaternion and the matrix rotate; in euler mode and split view the
// stack is re-solved every tick, continuously (in split view with follow on it follows).
void start_spin(DemoState& s, const glm::dvec3& axis, double degrees, double seconds);

// A drag from `from` to `to` (app/state/drag.h), the cursor moving steadily over `seconds`
// (0: at once).
void start_drag(DemoState& s, const glm::dvec2& from, const glm::dvec2& to, double seconds);

// One tick of the running animation (none: nothing), then follow and trail.
void advance_animation(DemoState& s);
// All the ticks left: the running animation ends where it would have ended.
void finish_animation(DemoState& s);

}  // namespace gd
