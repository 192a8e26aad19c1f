// Timed commands: `animate` spreads a turn, nudge or rotate over time, `interpolate` moves the
// stack (lerp of the angles) and the quaternion (slerp) to new angles. Script time advances in
// ticks (app/state.h); each tick is computed from the start, so the last one gives exactly the
// state the untimed command would have given.
#pragma once

#include "app/command.h"

namespace gd {

// Script ticks for a duration (at least 1 for a timed command).
int ticks_for(double seconds);

// Starts spreading `inner` (turn, nudge, or [repeat N] rotate) over `seconds`.
void start_sweep(DemoState& s, const Command& inner, double seconds);
// Starts the stack's lerp and the quaternion's slerp to `to` (degrees) over `seconds`.
void start_interpolation(DemoState& s, const EulerAngles& to, double seconds);

// One tick of the running animation (none: nothing), then follow and trail.
void advance_animation(DemoState& s);
// All the ticks left: the running animation ends where it would have ended.
void finish_animation(DemoState& s);

}  // namespace gd
