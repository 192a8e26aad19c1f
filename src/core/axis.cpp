#include "core/axis.h"

#include <cctype>

#include "core/angles.h"

namespace gd {

char axis_letter(Axis a) { return "XYZ"[static_cast<int>(a)]; }

std::optional<Axis> parse_axis(char c) {
  switch (std::toupper(static_cast<unsigned char>(c))) {
    case 'X': return Axis::X;
    case 'Y': return Axis::Y;
    case 'Z': return Axis::Z;
    default: return std::nullopt;
  }
}

glm::vec3 axis_vector(Axis a) {
  glm::vec3 v(0.0f);
  v[static_cast<int>(a)] = 1.0f;
  return v;
}

glm::mat3 axis_rotation(Axis a, double degrees) {
  const SinCos t = sincos_deg(degrees);
  // glm::mat3 is indexed m[column][row].
  glm::mat3 m(1.0f);
  const int i = static_cast<int>(a);
  const int j = (i + 1) % 3;
  const int k = (i + 2) % 3;
  // Rotation in the (j, k) plane, positive from j towards k (right-handed about i).
  m[j][j] = t.c;
  m[j][k] = t.s;
  m[k][j] = -t.s;
  m[k][k] = t.c;
  return m;
}

glm::quat axis_quat(Axis a, double degrees) {
  const SinCos h = sincos_deg(degrees / 2.0);
  const glm::vec3 v = axis_vector(a) * h.s;
  return glm::quat(h.c, v.x, v.y, v.z);  // GLM constructor order: w, x, y, z
}

}  // namespace gd
