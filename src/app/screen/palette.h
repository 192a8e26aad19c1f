// Colours used everywhere (rings, axles, body axes, world axes, HUD). Axis colours come from the
// Okabe-Ito palette so X, Y and Z stay distinguishable for colour-blind viewers; the axis letter
// is always printed beside the colour as well.
#pragma once

#include <glm/glm.hpp>

#include "core/axis.h"

namespace gd::palette {

inline glm::vec4 axis(Axis a) {
  switch (a) {
    case Axis::X: return {0.835f, 0.369f, 0.000f, 1.0f};  // vermillion #D55E00
    case Axis::Y: return {0.000f, 0.620f, 0.451f, 1.0f};  // bluish green #009E73
    case Axis::Z: return {0.337f, 0.706f, 0.914f, 1.0f};  // sky blue #56B4E9
  }
  return glm::vec4(1.0f);
}
inline const glm::vec4 kLock{0.941f, 0.894f, 0.259f, 1.0f};  // yellow #F0E442: lock, warnings
inline const glm::vec4 kText{0.93f, 0.93f, 0.93f, 1.0f};
inline const glm::vec4 kDim{0.62f, 0.64f, 0.68f, 1.0f};
// Dim enough that the aircraft's belly and canopy stand out from it 3:1 (tests/golden/contrast).
inline const glm::vec4 kGrid{0.21f, 0.22f, 0.25f, 1.0f};
// Nose trails: the Euler stack's path and the quaternion's (or matrix's) path, Okabe-Ito reddish
// purple #CC79A7 and orange #E69F00, apart from the three axis colours and the lock yellow.
inline const glm::vec4 kTrailStack{0.800f, 0.475f, 0.655f, 1.0f};
inline const glm::vec4 kTrailModel{0.902f, 0.624f, 0.000f, 1.0f};
// The ring under the cursor (or being dragged), and the arcball's arc: white, apart from the
// axis colours and the lock yellow.
inline const glm::vec4 kHover{1.0f, 1.0f, 1.0f, 0.4f};
inline const glm::vec4 kArc{1.0f, 1.0f, 1.0f, 1.0f};
inline const glm::vec4 kGhost{0.80f, 0.82f, 0.88f, 0.33f};  // translucent earlier orientations

}  // namespace gd::palette
