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

// An arrow's shaft that labels keep off, but the one that names it (`owner`, a Label::key()): the
// body axes (x, y, z), the vector's v and v', and the gimbal's axles (each ring's letter, by
// gimbal_key), in world space.
struct LabelShaft {
  glm::vec3 from, to;
  std::string owner;
};
std::vector<LabelShaft> label_shafts(const DemoState& s, Mode shown);

// Adds the stage of model `shown` to `f` (its width and height set), framed into the largest
// rectangle `room` holds, or (the complex plane) around the panels anywhere in `room` where that
// draws it larger; labels at `label_em`, or at `min_em` where that does not fit. Item names start
// with `prefix`. The aircraft reaches `model_reach` times its largest extent from the origin
// (Overlay).
void add_stage(FrameData& f, const DemoState& s, Mode shown, const FontFace& font, float label_em,
               float min_em, const StageRoom& room, const std::string& prefix, float model_reach);

}  // namespace gd
