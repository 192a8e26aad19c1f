// Where things go on screen, computed before anything is drawn: the panels (HUD, caption, help,
// status, the halves of a split view) take their rectangles, the 3D view is framed into the
// largest free rectangle left (the complex plane, where that draws it larger, around the panels),
// and every item that teaches (gimbal, aircraft, axis letters, ghosts, the lost-direction arrow)
// gets the rectangle it is drawn in. `--print-layout` prints it.
#pragma once

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "render/frame_data.h"
#include "text/font_face.h"

namespace gd {

// Pixels, origin top left, right and bottom exclusive.
struct Rect {
  float l = 0, t = 0, r = 0, b = 0;
  float width() const { return r - l; }
  float height() const { return b - t; }
  bool empty() const { return r <= l || b <= t; }
  bool meets(const Rect& o) const { return l < o.r && o.l < r && t < o.b && o.t < b; }
  bool inside(const Rect& o) const { return l >= o.l && r <= o.r && t >= o.t && b <= o.b; }
  bool operator==(const Rect& o) const { return l == o.l && t == o.t && r == o.r && b == o.b; }
  Rect inset(float d) const { return {l + d, t + d, r - d, b - d}; }
  Rect moved(float dx, float dy) const { return {l + dx, t + dy, r + dx, b + dy}; }
  Rect united(const Rect& o) const;
  static Rect of(const glm::vec4& v) { return {v.x, v.y, v.z, v.w}; }
};

// The largest rectangle inside `area` that meets none of `panels` (largest by its shorter side,
// then by area): where a round stage fits best.
Rect largest_free(const Rect& area, const std::vector<Rect>& panels);

// Something the camera must keep inside the free rectangle: a sphere, grown on screen by a margin
// of pixels on every side (text anchored on it), or a point with a text box around it.
struct Keep {
  glm::vec3 centre{0.0f};
  float radius = 0.0f;
  // Pixels beyond the sphere's (or the point's) projection: left, top, right, bottom.
  glm::vec4 margin{0.0f};
  // Keeps of one group > 0 are one thing drawn across them (the complex plane's disc): framed
  // around the panels (framed_around), their common box keeps off every panel, not each one
  // alone.
  int group = 0;
};

// A panel goes elsewhere than its first place, or the stage out of the middle of its free
// rectangle, only where that draws the stage this much larger: a smaller gain is not worth the
// move.
constexpr float kLayoutGain = 1.05f;

// The room a stage may take: inside `area` (the view less its margins), meeting none of
// `panels` (each grown by the margin).
struct StageRoom {
  Rect area;
  std::vector<Rect> panels;
  bool holds(const Rect& r) const {
    return r.inside(area) &&
           std::none_of(panels.begin(), panels.end(), [&](const Rect& p) { return r.meets(p); });
  }
  // The largest rectangle it holds (largest_free): where a round stage fits best.
  Rect largest() const;
};

// The projection of a perspective camera (vertical field of view `fov_deg`) whose picture is
// scaled and moved so that everything in `keep`, seen through `view`, lies inside `free` of a
// viewport width x height, as large as it fits and centred in the room left.
// `fits` (when given) says whether everything fitted; when not, the picture is centred in `free`
// at the smallest scale.
glm::mat4 framed_projection(const glm::mat4& view, float fov_deg, int width, int height,
                            const Rect& free, const std::vector<Keep>& keep, bool* fits = nullptr);

// As framed_projection, but everything in `keep` (a group by its common box) anywhere in `room`,
// around its panels rather than in one rectangle free of them: the stage may reach past a
// panel's corner or under its edge (the z arrow under the HUD of the complex plane). Only where
// that is at least `gain` times as large as `least` (a framed_projection's scale, pixels per
// tangent unit); none otherwise.
std::optional<glm::mat4> framed_around(const glm::mat4& view, float fov_deg, int width, int height,
                                       const StageRoom& room, const std::vector<Keep>& keep,
                                       float least, float gain);
// The scale, in pixels per tangent unit, of a projection made by framed_projection.
float framing_scale(const glm::mat4& proj, int width);

// On-screen rectangles under a camera: a sphere's bounds (exact for a perspective camera), and a
// label's text box as the renderer draws it (centred on its anchor, baseline 0.35 em below it).
Rect sphere_rect(const glm::mat4& view, const glm::mat4& proj, int width, int height,
                 const glm::vec3& centre, float radius);
// The anchor of a world point in pixels (origin top left); false when it is behind the camera.
bool to_pixels(const glm::mat4& view_proj, int width, int height, const glm::vec3& p,
               glm::vec2& out);

// A label's text box around its anchor, as the renderer draws it (with its 1.5 px shadow):
// pixels left of, above, right of and below `at`.
glm::vec4 label_box(const Label& l, const FontFace& font);
// The rectangle of a box (label_box's four distances) around the point `at`.
Rect box_at(const glm::vec2& at, const glm::vec4& box);
// Whether any part of the segment a-b lies inside r (Liang-Barsky clipping).
bool segment_meets(const Rect& r, const glm::vec2& a, const glm::vec2& b);

// Lists every line of text the frame draws in `f.texts`: each non-empty line of each HUD block
// (under the block's panel) and each shown label (under `view`: "view" or "view euler"...), with
// the rectangle the renderer puts its glyphs in (the advance, one line height).
void add_text_items(FrameData& f, const FontFace& font, const std::string& view);

// The layout of a whole window, in window pixels, from the frames that draw it. Items include
// the text lines, named "text" (their panel and text in `texts`, parallel to the last ones).
struct ScreenLayout {
  int width = 0, height = 0;
  std::vector<NamedRect> panels, items;
  std::vector<TextItem> texts;
  // Where a script's `drag` points 0..1 lie (app/state/drag.h), one square a 3D view, unrounded:
  // a window pixel (x, y) is the point ((x - l) / (r - l), (y - t) / (b - t)).
  std::vector<glm::dvec4> drag_squares;
};
ScreenLayout screen_layout(const std::vector<FrameData>& frames, int width, int height);
std::string layout_json(const ScreenLayout& l);

}  // namespace gd
