// Principal axes and the rotations about them. Right-handed, +Y up (README, Conventions).
#pragma once

#include <optional>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace gd {

enum class Axis { X = 0, Y = 1, Z = 2 };

char axis_letter(Axis a);                        // 'X', 'Y', 'Z'
std::optional<Axis> parse_axis(char c);          // accepts x/y/z in either case
glm::vec3 axis_vector(Axis a);                   // unit vector along the axis
glm::mat3 axis_rotation(Axis a, double degrees);  // R_a(t), column vectors: v' = R v
glm::quat axis_quat(Axis a, double degrees);      // (cos t/2, sin t/2 * axis), half-angle form

}  // namespace gd
