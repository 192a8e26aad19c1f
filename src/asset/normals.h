// Normals: the matrix that carries them through a node transform, face normals, and smooth normals
// where given ones are unusable. (Flat normals, which glTF asks for when a primitive has none, are
// the renderer's: it shades such a primitive with each triangle's own normal, so no vertex is
// copied.)
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "asset/model.h"

namespace gd::asset {

// The matrix for normals under the linear part of `m`: the inverse transpose, computed as the
// cofactor matrix times sign(det). That is the same direction as inverse(M)^T wherever it exists,
// and stays finite for a singular M (a scale of 0), where the inverse does not exist. Normalise
// after use.
glm::dmat3 normal_matrix(const glm::dmat3& m);

// Unit normal of triangle (a, b, c) with counter-clockwise front faces; (0, 1, 0) for a degenerate
// triangle (zero area, or so large that the cross product is not finite), never NaN.
glm::vec3 face_normal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c);

// Area-weighted vertex normals (the sum of the un-normalised face cross products at each vertex),
// unit length; (0, 1, 0) where a vertex touches only degenerate triangles.
std::vector<glm::vec3> smooth_normals(const std::vector<Vertex>& vertices,
                                      const std::vector<std::uint32_t>& indices);

// Unit-length `n`, or `fallback` when n is zero-length or not finite.
glm::vec3 unit_or(const glm::dvec3& n, const glm::vec3& fallback);

}  // namespace gd::asset
