// Shoemake's arcball (Graphics Interface 1992): a drag from p0 to p1 on a virtual sphere under
// the mouse is a rotation, the product of two pure quaternions.
//
// Shoemake's own product p1 p0* = (p0.p1, p0 x p1) turns by twice the arc's angle, so that a
// drag across the whole sphere turns 360 degrees. Here the drag turns by the arc's angle: the
// product h p0* with h the unit bisector of p0 and p1 = (p0.h, p0 x h) = (cos t/2, sin t/2 axis),
// so the point grabbed on the sphere stays under the cursor as it moves.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace gd {

// The sphere point under a point of the sphere's disc on screen, in the disc's units (centre 0,
// radius 1; x right, y up): (x, y, sqrt(1 - x^2 - y^2)), z towards the viewer. Outside the disc
// the nearest rim point (z = 0), as in Shoemake. Precondition: finite input.
glm::dvec3 arcball_point(const glm::dvec2& disc);

// The rotation about p0 x p1 by the angle between them (the arc's angle, in [0, 180]), which
// carries p0 to p1. p0 and p1 opposite (both on the rim): 180 degrees about the view axis z, the
// one axis perpendicular to both that stays on screen. Preconditions: p0 and p1 unit.
glm::dquat arcball_turn(const glm::dvec3& p0, const glm::dvec3& p1);

}  // namespace gd
