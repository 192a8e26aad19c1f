// The 3D stage of one view: what it shows (the gimbal or the body axes, ghosts, trails, a vector
// under the sandwich product, the rotation's axis, or the complex plane), framed into the room the
// panels leave, with the rectangle of every item that teaches (for the layout).
#pragma once

#include <string>
#include <vector>

#include "app/screen/layout.h"
#include "app/state/state.h"
#include "render/frame_data.h"
#include "text/font_face.h"

namespace gd {

// The vertical field of view every 3D stage is seen with.
constexpr float kStageFovDeg = 38.0f;

// The stage is framed as the camera sees it from this distance; a camera nearer than that (the
// mouse wheel, a scripted view) shows it larger, one farther away smaller.
constexpr double kStageFramingDistance = 4.2;

// The orbit camera's view matrix at `distance` from the origin, which it looks at, +Y up.
glm::mat4 camera_view(const Camera& c, double distance);

// Text sizes for the window's height and the user's HUD scale, none under the legible minimum.
struct TextSizes {
  float main, caption, label, status, help, min;
};

// An arrow's shaft that labels keep off, but the one that names it (`owner`): the body axes
// (x, y, z), the vector's v and v', and the gimbal's axles (each ring's letter), in world space.
struct LabelShaft {
  glm::vec3 from, to;
  std::string owner;
};
std::vector<LabelShaft> label_shafts(const DemoState& s, Mode shown);

// A gimbal ring that labels keep off, but its own letter (`owner`) and that of the ring inside it
// (`held`: its axle ends on this ring, and its letter there): the circle of `radius` about the
// origin spanned by the unit vectors e1 and e2, in world space (the euler view's three), as thick
// as drawn (`tube`, each side: near lock the locked pair's halo).
struct LabelRing {
  glm::vec3 e1, e2;
  float radius, tube;
  std::string owner, held;
  bool names(const std::string& label) const { return label == owner || label == held; }
};
std::vector<LabelRing> label_rings(const DemoState& s, Mode shown);
// A ring's outline on screen as `n` segments (from, to), each point where the view projects it.
std::vector<std::pair<glm::vec2, glm::vec2>> ring_segments(const FrameData& f, const LabelRing& r,
                                                           int n = 64);
// Pixels on screen per world unit at the origin, at the scale the view draws the stage.
float px_per_unit(const FrameData& f);

// Adds the stage of model `shown` to `f` (its width and height set), framed into `free`; labels
// at `label_em`, or at `min_em` where that does not fit. Item names start with `prefix`. The
// aircraft reaches `model_reach` times its largest extent from the origin (Overlay).
void add_stage(FrameData& f, const DemoState& s, Mode shown, const FontFace& font, float label_em,
               float min_em, const Rect& free, const std::string& prefix, float model_reach);

}  // namespace gd
