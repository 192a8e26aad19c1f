// The last step of loading: centre the model on its bounding-box centre and scale it uniformly so
// that its largest extent is 1 (model.h). A uniform scale leaves normals unchanged.
#pragma once

#include "asset/model.h"

namespace gd::asset {

// Throws Problem when there is no vertex, a position is not finite, or every position is the same
// point (zero extent: there is no size to scale to).
void fit_unit_box(gd::Model& model);

// A fitted model's farthest vertex from its centre (the origin): at most sqrt(3)/2, a box's corner.
float reach(const gd::Model& model);

}  // namespace gd::asset
