// The HUD text for a state: plain lines, so tests can read what the lecturer will see.
#pragma once

#include <string>
#include <vector>

#include "app/state.h"
#include "render/frame_data.h"
#include "text/font_face.h"

namespace gd {

// The main panel (top left): mode, frame, order and its reading, angles, lock, q, R, errors, for
// the model `shown` (s.mode, or one half of a split view: euler or quaternion).
HudBlock hud_main(const DemoState& s, Mode shown, float size_px);
// The caption line (bottom centre), empty lines when there is none. A caption wider than
// max_width pixels (0: no limit) is broken at spaces into several lines.
HudBlock hud_caption(const DemoState& s, const TextMetrics& m, float max_width = 0.0f);
// How wide a caption's text may be across a frame of this width.
float caption_width(int frame_width, const TextMetrics& m);

// Sets b.rect: the block's panel in a frame of this size, from its anchor, offset and lines.
void place_block(HudBlock& b, const FontFace& font, int frame_width, int frame_height);

// The key overlay (centre): every key of app/keymap.h, then the lecture scenes by number.
HudBlock hud_help(const std::vector<std::string>& scenes, float size_px);
// The viewer's own lines (top right, not part of the state): first dim, the rest in yellow.
HudBlock hud_status(const std::vector<std::string>& lines, float size_px);

// Em size for a frame height: 0.036 H, times the user's scale. (DejaVu Sans Mono's cap height is
// 0.729 em: 2.6% of the image height, the projector minimum being 2.5%.)
float hud_em_px(int frame_height, float scale);

}  // namespace gd
