// Degree-based sine and cosine that are exact at multiples of 90 degrees, so the lecture's
// quarter-turn examples give exact 0 and 1 entries instead of 4.4e-08.
#pragma once

namespace gd {

// Double precision: float callers round once where they store the value.
struct SinCos {
  double s;
  double c;
};

SinCos sincos_deg(double degrees);

// Wraps an angle into (-180, 180].
double wrap_deg(double degrees);

constexpr double kPi = 3.14159265358979323846;
constexpr double deg_to_rad(double d) { return d * kPi / 180.0; }
constexpr double rad_to_deg(double r) { return r * 180.0 / kPi; }

}  // namespace gd
