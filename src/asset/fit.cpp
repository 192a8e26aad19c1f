// See fit.h. Done in double: (p - centre) / extent is at most 0.5 in size for every vertex, so even
// a model a few float ulps wide, or one spanning 1e38, maps to finite floats.
#include "asset/fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "asset/problem.h"

namespace gd::asset {

void fit_unit_box(gd::Model& model) {
  glm::dvec3 lo(std::numeric_limits<double>::infinity());
  glm::dvec3 hi(-std::numeric_limits<double>::infinity());
  std::size_t count = 0;
  for (const gd::Primitive& p : model.primitives) {
    for (const gd::Vertex& v : p.vertices) {
      const glm::dvec3 d(v.position);
      if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z)) {
        fail("a vertex position is NaN or infinite");
      }
      lo = glm::min(lo, d);
      hi = glm::max(hi, d);
      ++count;
    }
  }
  if (count == 0) fail("the model has no vertices");
  const glm::dvec3 size = hi - lo;
  const double extent = std::max(size.x, std::max(size.y, size.z));
  if (!(extent > 0.0))
    fail("all positions are the same point (zero extent), so the model has no size");
  const glm::dvec3 centre = (lo + hi) * 0.5;
  for (gd::Primitive& p : model.primitives) {
    for (gd::Vertex& v : p.vertices)
      v.position = glm::vec3((glm::dvec3(v.position) - centre) / extent);
  }
}

float reach(const gd::Model& model) {
  float r = 0.0f;
  for (const gd::Primitive& p : model.primitives)
    for (const gd::Vertex& v : p.vertices) r = std::max(r, glm::length(v.position));
  return r;
}

}  // namespace gd::asset
