// DemoState -> FrameData: the aircraft in its gimbal rings (Euler mode) or with its body axes
// (quaternion and matrix modes), world axes, a ground grid, the HUD. Pure math, no GL.
#pragma once

#include <string>
#include <vector>

#include "app/state/state.h"
#include "render/frame_data.h"
#include "text/font_face.h"

namespace gd {

// The frame of a single-view state (euler, quaternion or matrix mode), with its layout: panels
// placed, the stage framed into the room they leave. `font` measures the HUD.
FrameData build_frame(const DemoState& s, const FontFace& font, int width, int height);

// What the viewer adds that is not part of the state.
struct Overlay {
  std::vector<std::string> scenes;  // lecture scene titles for the help overlay, keys 1, 2, ...
  std::vector<std::string> status;  // top right: the scene and step, then a passing message
  // The model's farthest vertex from its centre, its largest extent being 1 (the loader's fit):
  // the stage keeps all of the aircraft in view by it. sqrt(3)/2 holds any model; the drivers
  // give the loaded one's (asset/fit.h: reach).
  float model_reach = 0.8661f;
};

// Everything to draw for a state, in order, each FrameData into its own viewport: one frame for
// a single view (the same as build_frame, plus help and status when asked for); for split, a
// background, the Euler half (left), the quaternion half (right) and an overlay across both
// (caption, help, status) that does not clear.
std::vector<FrameData> build_frames(const DemoState& s, const FontFace& font, int width, int height,
                                    const Overlay& overlay = {});

}  // namespace gd
