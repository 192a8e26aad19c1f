// Generated meshes for rings, axles and arrows, as plain Primitive data (no GL).
#pragma once

#include "asset/model.h"

namespace gd {

// Torus around +Z (the ring lies in the XY plane): ring radius R, tube radius r.
Primitive make_torus(float ring_radius, float tube_radius, int ring_segments, int tube_segments);
// Cylinder of radius 1 along +Y from y=0 to y=1, with caps.
Primitive make_cylinder(int segments);
// Cone with base radius 1 at y=0 and tip at y=1, with a base cap.
Primitive make_cone(int segments);
Primitive make_sphere(int rings, int segments);
// A tube of `radius` through `path` (world points; those closer than 1e-6 to the last one kept
// are skipped): a ring of `sides` vertices around each point, perpendicular to the path there,
// turned along the path without twisting (parallel transport), smooth normals, open ends.
// Empty when the path has fewer than two distinct points.
Primitive make_tube(const std::vector<glm::vec3>& path, float radius, int sides);

}  // namespace gd
