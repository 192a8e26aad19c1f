#include "core/angles.h"

#include <cmath>

namespace gd {

SinCos sincos_deg(double degrees) {
  const double quarter = degrees / 90.0;
  if (quarter == std::floor(quarter) && std::fabs(quarter) < 1e15) {
    // Exact quarter turns: 0, 90, 180, 270 (mod 360).
    const long long k = static_cast<long long>(quarter);
    switch (((k % 4) + 4) % 4) {
      case 0: return {0.0, 1.0};
      case 1: return {1.0, 0.0};
      case 2: return {0.0, -1.0};
      default: return {-1.0, 0.0};
    }
  }
  const double r = deg_to_rad(degrees);
  return {std::sin(r), std::cos(r)};
}

double wrap_deg(double degrees) {
  double w = std::fmod(degrees, 360.0);
  if (w <= -180.0) w += 360.0;
  if (w > 180.0) w -= 360.0;
  return w;
}

}  // namespace gd
