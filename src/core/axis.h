// Principal axes and the rotations about them. Right-handed, +Y up (README, Conventions).
//
// The rotation builders are templates on the scalar: float (the default, what the renderer and
// the float models use) and double (what the numbers the app shows are computed in). Both are
// instantiated in axis.cpp; no other scalar is.
#pragma once

#include <optional>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace gd {

enum class Axis { X = 0, Y = 1, Z = 2 };

char axis_letter(Axis a);                // 'X', 'Y', 'Z'
std::optional<Axis> parse_axis(char c);  // accepts x/y/z in either case

// Unit vector along the axis.
template <typename T = float>
glm::vec<3, T> axis_vector(Axis a);

// R_a(t), column vectors: v' = R v. Exact 0 and +-1 entries at multiples of 90 degrees.
template <typename T = float>
glm::mat<3, 3, T> axis_rotation(Axis a, double degrees);

// (cos t/2, sin t/2 * axis), half-angle form.
template <typename T = float>
glm::qua<T> axis_quat(Axis a, double degrees);

}  // namespace gd
