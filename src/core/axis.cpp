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

template <typename T>
glm::vec<3, T> axis_vector(Axis a) {
  glm::vec<3, T> v(T(0));
  v[static_cast<int>(a)] = T(1);
  return v;
}

template <typename T>
glm::mat<3, 3, T> axis_rotation(Axis a, double degrees) {
  const SinCos t = sincos_deg(degrees);
  // glm matrices are indexed m[column][row].
  glm::mat<3, 3, T> m(T(1));
  const int i = static_cast<int>(a);
  const int j = (i + 1) % 3;
  const int k = (i + 2) % 3;
  // Rotation in the (j, k) plane, positive from j towards k (right-handed about i).
  m[j][j] = static_cast<T>(t.c);
  m[j][k] = static_cast<T>(t.s);
  m[k][j] = static_cast<T>(-t.s);
  m[k][k] = static_cast<T>(t.c);
  return m;
}

template <typename T>
glm::qua<T> axis_quat(Axis a, double degrees) {
  const SinCos h = sincos_deg(degrees / 2.0);
  const glm::vec<3, T> v = axis_vector<T>(a) * static_cast<T>(h.s);
  return glm::qua<T>(static_cast<T>(h.c), v.x, v.y, v.z);  // GLM constructor order: w, x, y, z
}

template glm::vec<3, float> axis_vector<float>(Axis);
template glm::vec<3, double> axis_vector<double>(Axis);
template glm::mat<3, 3, float> axis_rotation<float>(Axis, double);
template glm::mat<3, 3, double> axis_rotation<double>(Axis, double);
template glm::qua<float> axis_quat<float>(Axis, double);
template glm::qua<double> axis_quat<double>(Axis, double);

}  // namespace gd
