// q and -q are the same rotation: the unit quaternions cover the rotations twice. A quaternion
// read back from a matrix or from Euler angles may come out with either sign; these keep an
// accumulated q's sign continuous where it is set from such a source.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace gd {

// -q: every component negated; the same matrix (glm::mat3_cast(-q) == glm::mat3_cast(q)).
glm::quat negated(const glm::quat& q);
glm::dquat negated(const glm::dquat& q);

// q or -q, whichever is nearer `previous` on the unit sphere (q . previous >= 0); q itself on
// a tie. The same rotation as q either way.
glm::quat nearest_sign(const glm::quat& q, const glm::quat& previous);
glm::dquat nearest_sign(const glm::dquat& q, const glm::dquat& previous);

}  // namespace gd
