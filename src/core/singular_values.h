// Singular values of a 3x3 matrix.
#pragma once

#include <glm/glm.hpp>

namespace gd {

// Largest first. One-sided Jacobi (Hestenes): plane rotations applied to the columns of m until
// every pair is orthogonal; the singular values are then the column lengths. This is Jacobi's
// eigenvalue method on m^T m without forming m^T m, so small singular values keep their
// relative precision. Precondition: finite entries.
glm::dvec3 singular_values(const glm::dmat3& m);

}  // namespace gd
