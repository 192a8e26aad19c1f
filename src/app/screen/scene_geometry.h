// The 3D content of a view as plain draw data: world axes and ground grid, the gimbal rings or
// the body axes, the lock arrow, ghosts and nose trails. Labels keep their world anchors; the frame
// builder puts them on screen (app/screen/layout.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/state/state.h"
#include "render/frame_data.h"

namespace gd {

// Everything the rings, axles, stand, lock arrow and their letters take lies within this radius
// of the origin, in any orientation: the stage the camera frames.
constexpr float kStageRadius = 1.46f;
// Where the stand holds the outer ring's axle, from the origin.
constexpr float kStandRadius = kRingRadius[0] + 0.28f;
// The sizes in world units of the aircraft and what is drawn about it. In the gimbal the aircraft
// (the model's largest extent of 1, times `aircraft`) sits inside the inner ring, and every ghost
// has that size. The quaternion and matrix views have no rings to clear: there the aircraft is
// the subject and drawn 2.45 times as large, its body axes, rotation axis and the angle's arc
// outside it. Where a vector is shown, v and v' are the subject, and where ghosts are, the
// aircraft stands beside them: everything keeps the gimbal's sizes.
struct BodySizes {
  float aircraft;       // largest extent
  float body_axes;      // the body axes' arrows: a unit column's length
  float rotation_axis;  // the rotation axis, each way from the origin
  float arc;            // the radius of the angle's arc about that axis
  float world_axes;     // the world axes, each way: beyond everything else, the frame it is in
  // Labels keep off the disc this sphere projects to: half the largest extent and a little more
  // holds the body (only corners of its box reach farther out).
  float core() const { return 0.6f / 1.1f * aircraft; }
};
constexpr BodySizes kGimbalBody{1.1f, 0.95f, 1.3f, 0.55f, 1.52f};
constexpr BodySizes kFreeBody{2.7f, 1.6f, 1.7f, 1.45f, 1.75f};
// Whether view `shown` has its subject alone, without rings, vector or ghosts: the quaternion and
// matrix views' aircraft (the free sizes), the complex plane's figure.
bool aircraft_alone(const DemoState& s, Mode shown);
BodySizes body_sizes(const DemoState& s, Mode shown);

// The world axes, `length` out each way with their letters just beyond, and the ground grid.
void add_world(FrameData& f, float length);
// Ring k's normal in its own gimbal frame (gimbal_frame): the ring is the circle of radius
// kRingRadius[k] about the origin in the plane normal to gimbal_frame * ring_normal. The drag
// picks rings from this same geometry.
glm::vec3 ring_normal(const EulerOrder& o, int k);
// What ring k's letter names (Label::names), 0 the outer: "gimbal 0" .. "gimbal 2".
std::string gimbal_key(int k);
// The three rings in their gimbal frames, axles, the stand, and near lock the halos and the arrow
// of the direction lost.
void add_rings(FrameData& f, const DemoState& s);
// A body axis's letter, lower case: "x", "y", "z" (the world's are "+X"...).
std::string body_axis_letter(Axis a);
// The body axes as arrows of `length`: the orientation's columns. With unit_marks (a drifted
// matrix, no rotation), a white ring on each column's line where a unit-length column's shaft
// would end.
void add_body_axes(FrameData& f, const glm::mat3& orientation, float length,
                   bool unit_marks = false);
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
// The arc from v (as drawn) to v' = q v q^-1 about q's axis, in `segments` pieces.
std::vector<glm::vec3> vector_arc(const glm::dvec3& v, const glm::quat& q, int segments);
// A rotation's axis (unit), angle, and the arc of that angle drawn across the axis; none for the
// identity (no axis to show).
struct AngleArc {
  glm::vec3 axis;
  double degrees;
  std::vector<glm::vec3> arc;
};
std::optional<AngleArc> angle_arc(const glm::quat& q, const BodySizes& sizes);
// The rotation's axis through the origin, with an arc of its angle (quaternion and matrix modes),
// at the sizes given.
void add_axis_angle(FrameData& f, const glm::quat& q, const BodySizes& sizes);
// The complex plane (Re right, Im up, seen from the front): unit circle, the circle of radius 2
// where the plane reaches it, z as an arrow, and the aircraft seen from above, turned by arg z
// and scaled by |z|.
void add_complex_plane(FrameData& f, const Complex& z);
// The complex plane's disc: the unit circle, its labels and a figure up to |z| = 1.5. One scale
// whatever z is: a z farther out reaches past the disc with its arrow and letter, and the view
// keeps those in too, on their side alone, so the unit circle stays large.
constexpr float kComplexPlaneRadius = 1.45f;
// The figure's largest extent at |z| = 1.
constexpr float kFigureSize = 0.9f;

}  // namespace gd
