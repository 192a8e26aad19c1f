// The HUD text for a state: plain lines, so tests can read what the lecturer will see.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "app/screen/palette.h"
#include "app/state/state.h"
#include "render/frame_data.h"
#include "text/font_face.h"

namespace gd {

// The most characters a line of the main HUD panel holds, in any mode ("  axis (-0.43, -0.88,
// -0.21) 134.8°"): the panel's text size is the one at which such a line fits, so that it stays
// when the mode changes. The layout test checks every panel's lines against it.
constexpr size_t kHudWidestLine = 35;

// The main panel (top left) for the model `shown` (s.mode, or one half of a split view: euler
// or quaternion): full (order and reading, angles, lock, q, R, errors) or compact (the essentials).
// Lines are at most kHudColumns characters: the panel is a narrow column.
constexpr size_t kHudColumns = 26;
// One line of a panel, in the text colour unless told otherwise.
inline void add_line(HudBlock& b, std::string text, glm::vec4 color = palette::kText) {
  b.lines.push_back({std::move(text), color});
}
HudBlock hud_main(const DemoState& s, Mode shown, float size_px, bool compact);
// Side panels (top right): the sandwich product's steps for the vector shown, and the converter
// (the orientation as Euler angles, both solutions, axis and angle, q and R).
HudBlock hud_vector(const DemoState& s, float size_px);
HudBlock hud_forms(const DemoState& s, float size_px);
// The rotation whose axis and angle the HUD prints and the view draws: the orientation, or for a
// matrix that is no rotation (core/matrix_model.h: is_rotation) the rotation nearest it.
glm::quat axis_angle_rotation(const DemoState& s, Mode shown);
// q for its axis and angle as the HUD prints them beside q: where q's w prints as 0.000 the turn
// is a half turn to that precision, about q's own x, y, z (w = -3e-8 would give the negative
// axis: the same rotation, the opposite sign to what a student reads off q); else q.
glm::dquat as_printed(const glm::dquat& q);

// The caption (bottom centre, opaque): its words in balanced lines no wider than max_width
// pixels, broken only between groups (caption_groups) unless keep_groups is false.
HudBlock hud_caption(const DemoState& s, const TextMetrics& m, float max_width,
                     bool keep_groups = true);
// How wide a caption's text may be across a frame of this width.
float caption_width(int frame_width, const TextMetrics& m);

// The key overlay: every row of the key table, then the lecture scenes by number and title.
// Opaque. Forms, from the roomiest: Stacked (the scenes after the keys, several a line),
// TwoColumns (the scenes one a line beside the keys), Short (two columns of the keys and what
// they do, without the script line each runs), Numbers (the scenes as one line of numbers).
enum class HelpForm { Stacked, TwoColumns, Short, Numbers };
HudBlock hud_help(const std::vector<std::string>& scenes, float size_px,
                  HelpForm form = HelpForm::Stacked);
// The viewer's own lines (top right, not part of the state): first dim, the rest in yellow, each
// wrapped to max_width pixels.
HudBlock hud_status(const std::vector<std::string>& lines, const TextMetrics& m, float max_width);

// Sets b.rect: the block's panel in a frame of this size, from its anchor, offset and lines.
void place_block(HudBlock& b, const FontFace& font, int frame_width, int frame_height);

// Em sizes: the requested size for a frame height (0.036 H times the HUD scale), and the
// smallest size whose lines are 3% of the frame's height (legible from the back of a hall).
float hud_em_px(int frame_height, float scale);
float min_text_em(const FontFace& font, int frame_height);

// Text broken between caption_groups into lines of at most `columns` characters (a longer group
// has a line of its own), later lines indented; and
// into balanced lines of at most max_width pixels (as few lines as fit, each as even as that
// number of lines allows).
std::vector<std::string> wrap_words(const std::string& text, size_t columns,
                                    const std::string& indent);
std::vector<std::string> balanced_lines(const std::string& text, const TextMetrics& m,
                                        float max_width, bool keep_groups = false);
// A caption's words, joined where a line must not break: inside a bracketed group ([...],
// (...), ||...||), after a number ("8 mantissa bits", "0 1 0") unless a clause ends there, and
// around a symbol that binds both sides ("R = Ry", "R <- dR").
std::vector<std::string> caption_groups(const std::string& text);

}  // namespace gd
