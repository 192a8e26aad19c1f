// Internal to the command layer: the verb rows of each topic, in table order. Each topic file
// holds its rows next to the parse and apply functions they name; app/verbs/verb_table.cpp joins
// them.
#pragma once

#include <vector>

#include "app/verbs/command.h"

namespace gd::verbs {

const std::vector<Verb>& orientation();    // mode, order, frame, euler, turn, rotate, nudge, ...
const std::vector<Verb>& camera();         // view, orbit, zoom
const std::vector<Verb>& display();        // hud, caption, help, trail, ghost
const std::vector<Verb>& timeline();       // defaults, animate, interpolate, and the driver verbs
const std::vector<Verb>& forms();          // set, vector, forms
const std::vector<Verb>& complex_plane();  // cturn, cmul, cset
const std::vector<Verb>& motion();         // spin, negate, plot

}  // namespace gd::verbs
