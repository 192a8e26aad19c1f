// See normals.h. Cross products are taken in double: float positions of 1e20 would overflow a float
// cross product to infinity.
#include "asset/normals.h"

#include <cmath>

namespace gd::asset {

namespace {
const glm::vec3 kUp(0.0f, 1.0f, 0.0f);

glm::dvec3 cross_of(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::dvec3 da(a), db(b), dc(c);
  return glm::cross(db - da, dc - da);
}
}  // namespace

glm::vec3 unit_or(const glm::dvec3& n, const glm::vec3& fallback) {
  const double len = glm::length(n);
  if (!std::isfinite(len) || !(len > 1e-300)) return fallback;
  const glm::vec3 u(n / len);
  if (!std::isfinite(u.x) || !std::isfinite(u.y) || !std::isfinite(u.z)) return fallback;
  return u;
}

glm::dmat3 normal_matrix(const glm::dmat3& m) {
  // With columns a, b, c: cofactor(M) = [b x c, c x a, a x b] = det(M) * inverse(M)^T.
  const glm::dmat3 cof(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1]));
  return glm::determinant(m) < 0.0 ? -cof : cof;
}

glm::vec3 face_normal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  return unit_or(cross_of(a, b, c), kUp);
}

std::vector<glm::vec3> smooth_normals(const std::vector<Vertex>& vertices,
                                      const std::vector<std::uint32_t>& indices) {
  std::vector<glm::dvec3> sum(vertices.size(), glm::dvec3(0.0));
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const std::uint32_t i0 = indices[t], i1 = indices[t + 1], i2 = indices[t + 2];
    const glm::dvec3 n =
        cross_of(vertices[i0].position, vertices[i1].position, vertices[i2].position);
    if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z)) continue;
    sum[i0] += n;
    sum[i1] += n;
    sum[i2] += n;
  }
  std::vector<glm::vec3> out(vertices.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = unit_or(sum[i], kUp);
  return out;
}

}  // namespace gd::asset
