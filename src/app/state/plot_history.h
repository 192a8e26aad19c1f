// The recent motion the plots draw: one sample a tick of scene time (animations and waits; the
// viewer's idle time is not scene time, so a resting chart holds still), the last kPlotSeconds
// of it. A command
// that sets the state at once adds a sample that does not join the one before (a break in the
// lines, and no rate across it).
#pragma once

#include "app/state/state.h"

namespace gd {

constexpr long long kPlotTicks = static_cast<long long>(kPlotSeconds) * kTicksPerSecond;

// One tick has passed and the state is that tick's (an animation's step).
void tick_history(DemoState& s);
// `ticks` ticks pass with the state as it is (a wait): the lines run on flat, at no more cost
// than the samples the chart can show.
void pass_time(DemoState& s, long long ticks);
// The state may have changed at once (a command): a sample that does not join, when it did.
void note_jump(DemoState& s);
void clear_history(DemoState& s);

}  // namespace gd
