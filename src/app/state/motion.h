// State changes that several verbs and the animation share: turning the models, what a nudge
// turns, the nose trail, and the split view's stack that follows the quaternion.
#pragma once

#include <functional>

#include <cstdint>
#include <optional>
#include <string>

#include "app/state/state.h"

namespace gd {

// Both stores take every rotation, so that switching between them compares like with like.
// Polled between blocks of 65,536 products while a long `repeat` runs (up to 10^8 products, many
// seconds): it may throw to stop the work (a batch's time limit, app/scenes/player.cpp). One per
// thread; empty: nothing is polled. Returns the one it replaces.
using LongWorkCheck = std::function<void()>;
LongWorkCheck set_long_work_check(LongWorkCheck check);

void rotate_models(DemoState& s, Axis axis, double degrees, Frame frame, std::uint64_t times);
// The same about any unit axis.
void rotate_models(DemoState& s, const glm::dvec3& axis, double degrees, Frame frame,
                   std::uint64_t times);

// The gimbal a nudge about `axis` turns in `order`: the innermost one about that axis (proper
// Euler orders name an axis twice); nullopt when no gimbal turns about it (Z in XYX).
std::optional<Gimbal> gimbal_for_axis(const EulerOrder& order, Axis axis);

// What a nudge turns in this state: the stack's gimbal about the axis (none if the order has no
// such gimbal), and whether the quaternion and matrix rotate.
struct NudgeTarget {
  bool stack = false;
  std::optional<Gimbal> gimbal;
  bool model = false;
};
NudgeTarget nudge_target(const DemoState& s, Axis axis);
// The HUD note for a nudge about an axis the order has no gimbal for.
std::string no_gimbal_note(const EulerOrder& order, Axis axis);

// Complex mode: z <- z w, remembering the factor (the HUD shows the product).
void multiply_z(DemoState& s, const Complex& w);

// Appends the nose tips of the stack and of the accumulated model to the trails (when on).
void record_trail(DemoState& s);
void clear_trails(DemoState& s);
// Split view with follow on: the stack takes the angles it needs to show the quaternion, of its
// two solutions the one nearest its angles (so it moves continuously; resolved_angles).
void follow_quaternion(DemoState& s);

// The angles that give q in `order`, of the solutions (and their +-360 turns) the one nearest
// `previous`, each wrapped into (-180, 180]: a stack re-solved every tick moves continuously,
// and at lock splits the locked turn as `previous` did.
EulerAngles resolved_angles(const EulerOrder& order, const glm::dquat& q,
                            const EulerAngles& previous);

}  // namespace gd
