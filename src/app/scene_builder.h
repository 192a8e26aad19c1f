// DemoState -> FrameData: the aircraft in its gimbal rings (Euler mode) or with its body axes
// (quaternion and matrix modes), world axes, a ground grid, the HUD. Pure math, no GL.
#pragma once

#include "app/state.h"
#include "render/frame_data.h"

namespace gd {

FrameData build_frame(const DemoState& s, int width, int height);

// The camera alone (used for picking and tests): view and projection for a state and size.
void camera_matrices(const DemoState& s, int width, int height, glm::mat4& view, glm::mat4& proj);

}  // namespace gd
