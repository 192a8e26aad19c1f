// An Euler stack asked to turn its body as the hand turns it (the arcball in euler mode): the
// gimbals take the rates the rate map gives for that turn, integrated in small steps, with the
// rates capped, so that near lock the stack cannot do the part of the turn along the direction
// it is losing.
#pragma once

#include <glm/glm.hpp>

#include "core/euler.h"
#include "core/frame.h"

namespace gd {

// No gimbal turns more than this many degrees per degree the hand turns the body. For Tait-Bryan
// orders the turn about the lost direction needs 1/cos b per degree (the inner gimbal), so the
// cap bites within 5.74 degrees of lock (cos b < 1/10).
constexpr double kFollowRateCap = 10.0;
// The longest step of the integration, in degrees any gimbal turns in it.
constexpr double kFollowStepDegrees = 0.25;

// The gimbal rates (outer, middle, inner; rad per rad of the hand's turn) for the body angular
// velocity w (world frame; rad per rad, any length) at `deg`, capped. w splits into its part in
// the plane of the outer and middle axes (always perpendicular: done by those two gimbals at
// rates |w| at most) and its part along their normal, the lost direction of lock_info, which
// needs rate_map times it. Of that part the largest share t in [0, 1] is done for which no
// gimbal rate exceeds cap |w|; within kLockedDegrees of lock (the HUD's LOCKED) none of it.
// `share` gets t.
glm::dvec3 capped_rates(const EulerOrder& order, const EulerAngles& deg, const glm::dvec3& w,
                        double cap = kFollowRateCap, double* share = nullptr);

struct StackFollow {
  EulerAngles angles{0.0};   // where the stack ends (degrees, not wrapped)
  double least_share = 1.0;  // the smallest share of the lost-direction part done in any step
  double max_gain = 0.0;     // the largest |gimbal rate| / |hand's rate| over the steps
  double missed_deg = 0.0;   // angle between the asked orientation and the stack's at the end
};

// Turns the stack's body by `degrees` about the unit `axis`, read in the world frame (global:
// R <- dR R) or in the body's own axes as they turn (local: R <- R dR), in steps of at most
// kFollowStepDegrees of any gimbal (Runge-Kutta 4). Away from lock the stack ends where dR R (or
// R dR) is, to within 1e-3 degrees.
StackFollow follow_body_turn(const EulerOrder& order, const EulerAngles& deg,
                             const glm::dvec3& axis, double degrees, Frame frame,
                             double cap = kFollowRateCap);

}  // namespace gd
