#include "render/line_quads.h"

#include <algorithm>
#include <cmath>

namespace gd {

float line_width_px(int frame_height) {
  return std::max(1.0f, std::round(static_cast<float>(frame_height) / 1080.0f));
}

std::vector<glm::vec3> line_quads(const std::vector<LineVertex>& lines, const glm::mat4& view_proj,
                                  int width, int height, float width_px) {
  std::vector<glm::vec3> out;
  out.reserve(lines.size() / 2 * 6);
  // Half the width, in device units along x and along y (the viewport spans 2 of them).
  const glm::vec2 half(width_px / static_cast<float>(width), width_px / static_cast<float>(height));
  const glm::vec2 pixels(0.5f * static_cast<float>(width), 0.5f * static_cast<float>(height));
  for (size_t i = 0; i + 1 < lines.size(); i += 2) {
    const glm::vec4 a = view_proj * glm::vec4(lines[i].position, 1.0f);
    const glm::vec4 b = view_proj * glm::vec4(lines[i + 1].position, 1.0f);
    if (a.w <= 1e-5f || b.w <= 1e-5f) continue;
    const glm::vec3 na = glm::vec3(a) / a.w, nb = glm::vec3(b) / b.w;
    const glm::vec2 d = (glm::vec2(nb) - glm::vec2(na)) * pixels;
    const float len = glm::length(d);
    if (len < 1e-4f) continue;
    const glm::vec2 n = glm::vec2(-d.y, d.x) / len * half;
    const glm::vec3 off(n, 0.0f);
    out.insert(out.end(), {na + off, nb + off, nb - off, na + off, nb - off, na - off});
  }
  return out;
}

}  // namespace gd
