// The 3D content of a view as plain draw data: world axes and ground grid, the gimbal rings or
// the body axes, the lock arrow, ghosts and nose trails. Labels keep their world anchors; the frame
// builder puts them on screen (app/screen/layout.h).
#pragma once

#include <string>
#include <vector>

#include "app/state/state.h"
#include "render/frame_data.h"

namespace gd {

// Everything the rings, axles, stand, lock arrow and their letters take lies within this radius
// of the origin, in any orientation: the stage the camera frames.
constexpr float kStageRadius = 1.46f;
// A ghost (the aircraft at 1.1 times a largest extent of 1) lies within this radius of its place.
constexpr float kGhostRadius = 0.96f;
// Labels keep off the disc this sphere projects to: half the aircraft's largest extent of 1.1,
// and a little more, holds its body (only corners of its box reach out to kGhostRadius).
constexpr float kAircraftCore = 0.6f;
// World axes run out to this distance, with their letters just beyond.
constexpr float kWorldAxisLength = 1.7f;
constexpr float kWorldLabelAt = 1.78f;

void add_world(FrameData& f);
// Ring k's normal in its own gimbal frame (gimbal_frame): the ring is the circle of radius
// kRingRadius[k] about the origin in the plane normal to gimbal_frame * ring_normal. The drag
// picks rings from this same geometry.
glm::vec3 ring_normal(const EulerOrder& o, int k);
// The three rings in their gimbal frames, axles, the stand, and near lock the halos and the arrow
// of the direction lost.
void add_rings(FrameData& f, const DemoState& s);
// A body axis's letter, lower case: "x", "y", "z" (the world's are "+X"...).
std::string body_axis_letter(Axis a);
// The body axes' arrows' length (a unit column's).
constexpr float kBodyAxisLength = 0.95f;
// The body axes as arrows: the orientation's columns. With unit_marks (a drifted matrix, no
// rotation), a white ring on each column's line where a unit-length column's shaft would end.
void add_body_axes(FrameData& f, const glm::mat3& orientation, bool unit_marks = false);
// The arcball drag's arc on its sphere, from the grabbed point to the cursor's.
void add_drag_arc(FrameData& f, const Drag& d);
void add_ghosts(FrameData& f, const DemoState& s);
// A nose trail as rods between its points (at most a few hundred, evenly thinned).
void add_trail(FrameData& f, const std::vector<glm::vec3>& pts, const glm::vec4& color,
               float radius);
glm::vec4 dim(glm::vec4 c, float k);
// An arrow from the origin of `frame` along `dir` (a drifted matrix shows as a longer or shorter,
// skewed arrow), of `length`, shaft radius r.
void add_arrow(FrameData& f, const glm::mat4& frame, const glm::vec3& dir, float length, float r,
               const glm::vec4& color);

// The lecture's second half (app/screen/lecture_geometry.cpp).
// A vector under the sandwich product: v and v' = q v q^-1 as arrows from the origin (drawn at
// most kVectorDrawn long), the arc from one to the other about q's axis, and their letters.
constexpr float kVectorDrawn = 1.6f;
// v as its arrow is drawn: along v, at most kVectorDrawn long.
glm::vec3 vector_drawn(const glm::dvec3& v);
void add_vector(FrameData& f, const glm::dvec3& v, const glm::quat& q);
// The rotation's axis through the origin, with an arc of its angle (quaternion and matrix modes).
void add_axis_angle(FrameData& f, const glm::quat& q);
// The complex plane (Re right, Im up, seen from the front): unit circle, the circle of radius 2
// where the plane reaches it, z as an arrow, and the aircraft seen from above, turned by arg z
// and scaled by |z|.
void add_complex_plane(FrameData& f, const Complex& z);
// What the complex plane keeps inside the view, around the origin.
float complex_plane_radius(const Complex& z);

}  // namespace gd
