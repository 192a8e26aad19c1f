// The HUD text for a state: plain lines, so tests can read what the lecturer will see.
#pragma once

#include <string>
#include <vector>

#include "app/state.h"
#include "render/frame_data.h"

namespace gd {

// The main panel (top left): mode, frame, order and its reading, angles, lock, q, R, errors.
// in_split: s is one half of a split view (shown as euler or quaternion).
HudBlock hud_main(const DemoState& s, float size_px, bool in_split = false);
// The caption line (bottom centre), empty lines when there is none. A caption longer than
// max_chars (0: no limit) is broken at spaces into several lines.
HudBlock hud_caption(const DemoState& s, float size_px, size_t max_chars = 0);
// About how tall a block of `lines` lines is on screen, its margin included (to stack blocks).
float hud_block_height(size_t lines, float size_px);
// How many caption characters fit across a frame at this em size.
size_t caption_chars(int frame_width, float size_px);

// The key overlay (centre): every key of app/keymap.h, then the lecture scenes by number.
HudBlock hud_help(const std::vector<std::string>& scenes, float size_px);
// The viewer's own lines (top right, not part of the state): first dim, the rest in yellow.
HudBlock hud_status(const std::vector<std::string>& lines, float size_px);

// Em size for a frame height: DejaVu Sans Mono's cap height is 0.729 em, so 0.036 H gives a cap
// height of 2.6% of the image height (the projector minimum is 2.5%), times the user's scale.
float hud_em_px(int frame_height, float scale);

}  // namespace gd
