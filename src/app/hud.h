// The HUD text for a state: plain lines, so tests can read what the lecturer will see.
#pragma once

#include <vector>

#include "app/state.h"
#include "render/frame_data.h"

namespace gd {

// The main panel (top left): mode, frame, order and its reading, angles, lock, q, R, errors.
HudBlock hud_main(const DemoState& s, float size_px);
// The caption line (bottom centre), empty lines when there is none.
HudBlock hud_caption(const DemoState& s, float size_px);

// Em size for a frame height: DejaVu Sans Mono's cap height is 0.729 em, so 0.036 H gives a cap
// height of 2.6% of the image height (the projector minimum is 2.5%), times the user's scale.
float hud_em_px(int frame_height, float scale);

}  // namespace gd
