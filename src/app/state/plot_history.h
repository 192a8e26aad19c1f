// The recent motion the plots draw: one sample a tick of script time (animations, waits, and in
// the viewer the time that passes while a plot scrolls), the last kPlotSeconds of it. A command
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

// Whether the viewer must let time pass for the shown plot: something moved within the chart's
// time span, so it still scrolls. A chart that shows only flat lines needs no frames.
bool plot_needs_time(const DemoState& s);

}  // namespace gd
