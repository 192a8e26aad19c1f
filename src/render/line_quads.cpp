#include "render/line_quads.h"

#include <algorithm>
#include <cmath>

namespace gd {

float line_width_px(int frame_height) {
  return std::max(1.0f, std::round(static_cast<float>(frame_height) / 1080.0f));
}

bool segment_quad(const glm::vec3& a, const glm::vec3& b, const glm::mat4& view_proj, int width,
                  int height, float width_px, glm::vec3 out[6]) {
  const glm::vec4 ca = view_proj * glm::vec4(a, 1.0f), cb = view_proj * glm::vec4(b, 1.0f);
  if (ca.w <= 1e-5f || cb.w <= 1e-5f) return false;
  const glm::vec3 na = glm::vec3(ca) / ca.w, nb = glm::vec3(cb) / cb.w;
  // Across the segment in pixels, then half the width in device units along x and y (the
  // viewport spans 2 of them each way).
  const glm::vec2 pixels(0.5f * static_cast<float>(width), 0.5f * static_cast<float>(height));
  const glm::vec2 d = (glm::vec2(nb) - glm::vec2(na)) * pixels;
  const float len = glm::length(d);
  if (len < 1e-4f) return false;
  const glm::vec2 half(width_px / static_cast<float>(width), width_px / static_cast<float>(height));
  const glm::vec3 off(glm::vec2(-d.y, d.x) / len * half, 0.0f);
  const glm::vec3 quad[6] = {na + off, nb + off, nb - off, na + off, nb - off, na - off};
  std::copy(quad, quad + 6, out);
  return true;
}

std::vector<glm::vec3> line_quads(const std::vector<LineVertex>& lines, const glm::mat4& view_proj,
                                  int width, int height, float width_px) {
  std::vector<glm::vec3> out;
  out.reserve(lines.size() / 2 * 6);
  glm::vec3 quad[6];
  for (size_t i = 0; i + 1 < lines.size(); i += 2)
    if (segment_quad(lines[i].position, lines[i + 1].position, view_proj, width, height, width_px,
                     quad))
      out.insert(out.end(), quad, quad + 6);
  return out;
}

}  // namespace gd
