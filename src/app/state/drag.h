// Grabbing the gimbal with the mouse, or with a script's `drag`: the same picking and the same
// state changes for both.
//
// Points are in 0..1 of the 3D view, x right, y down: the square, around the camera's line of
// sight, that the stage (kStageRadius) fills when seen from the framing distance. At the default
// distance the outer ring spans about 0.12 to 0.88. The viewer maps a cursor to it through the
// frame's own projection (view_point), so a drag means the same in a window of any size.
//
// A drag that starts on a ring (euler mode; within the drawn halo tube of its circle, the nearest
// along the cursor's ray) turns that gimbal alone. A ring turns about its axle, which lies in its
// plane, so the grabbed point P moves by u x P per radian: the turn is the cursor's move along
// that motion as seen on screen (g, view units per radian) over |g|^2, so the grabbed point
// follows the cursor's component along its path. Where that motion is mostly towards the camera
// (the ring seen face-on, or P near the axle) |g| is floored at a quarter of the ring's radius
// as seen, so that a small move stays a small turn. A drag that starts
// anywhere else is the arcball (core/arcball.h) on the sphere of the outer ring's radius about
// the aircraft: in quaternion and matrix modes dq is applied as q <- dq q (global) or q <- q dq
// (local, where the grabbed points are read in the body's axes, so dq is the same turn written
// in body axes: the sphere turns with the body); in euler mode the stack is asked for the same
// body turn through the capped rate map (core/stack_follow.h).
//
// Each move is computed from the drag's start, so where a drag ends depends only on its two end
// points, however many moves the cursor made between.
#pragma once

#include <optional>
#include <string>

#include "app/state/state.h"
#include "render/frame_data.h"

namespace gd {

// What a `drag` command does (Command::step): a script's whole drag, or the mouse's steps.
enum class GrabStep { Whole = 0, Press = 1, Move = 2, Release = 3 };

// The ring under a point, in euler mode (none elsewhere, or off the rings).
std::optional<Gimbal> ring_at(const DemoState& s, const glm::dvec2& at);

// The button goes down at `at`, moves to `at`, comes up.
void begin_drag(DemoState& s, const glm::dvec2& at);
void drag_to(DemoState& s, const glm::dvec2& at);
void end_drag(DemoState& s);

// The arcball's sphere (world units) and where a view point lies on it (world, unit).
constexpr double kArcballRadius = 1.12;  // the outer ring's
glm::dvec3 arcball_world_point(const Camera& c, const glm::dvec2& at);

// A world point's place in view units under the camera; false behind it.
bool view_point_of(const Camera& c, const glm::dvec3& world, glm::dvec2& out);

// A pixel of a single view's frame (origin top left of its viewport) in view units, through the
// frame's own projection: what the viewer hands the drag for the cursor.
glm::dvec2 view_point_at(const FrameData& f, const glm::dvec2& pixel);
// The other way: where a view point lies in the frame (pixels from its viewport's top left).
glm::dvec2 pixel_at(const FrameData& f, const glm::dvec2& at);

// "ring outer", "ring middle", "ring inner".
std::string ring_item_name(Gimbal g);

}  // namespace gd
