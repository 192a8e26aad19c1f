// Complex numbers rotate in 2D (LECTURE.md section 5): z = a + bi. Multiplying by z scales by
// |z| and turns by arg z, so magnitudes multiply and angles add.
#pragma once

#include <complex>

#include <glm/glm.hpp>

namespace gd {

using Complex = std::complex<double>;

// (a + bi)(c + di) = (ac - bd) + (ad + bc)i, written out as in the lecture.
Complex complex_multiply(const Complex& z, const Complex& w);

double complex_length(const Complex& z);     // |z| = sqrt(a^2 + b^2)
double complex_angle_deg(const Complex& z);  // arg z in (-180, 180]; 0 for z = 0

// cos D + i sin D: the unit number that turns by D degrees. Exact at multiples of 90.
Complex unit_complex(double degrees);

// Multiplication by z as a 2x2 rotation-scale matrix, rows [[a, -b], [b, a]] (stored
// column-major like every glm matrix): complex_matrix(z) * (c, d) = (Re zw, Im zw), w = c + di.
glm::dmat2 complex_matrix(const Complex& z);

}  // namespace gd
