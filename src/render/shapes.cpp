#include "render/shapes.h"

#include <cmath>

namespace gd {

namespace {
constexpr float kTau = 6.28318530717958647692f;

void add_quad(Primitive& p, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  p.indices.insert(p.indices.end(), {a, b, c, a, c, d});
}

// Flat disc at height y facing `up` (+1 or -1).
void add_cap(Primitive& p, int segments, float y, float up) {
  const auto centre = static_cast<std::uint32_t>(p.vertices.size());
  p.vertices.push_back({{0, y, 0}, {0, up, 0}});
  for (int i = 0; i <= segments; ++i) {
    const float t = kTau * static_cast<float>(i) / static_cast<float>(segments);
    p.vertices.push_back({{std::cos(t), y, std::sin(t)}, {0, up, 0}});
  }
  for (int i = 0; i < segments; ++i) {
    const std::uint32_t a = centre + 1 + static_cast<std::uint32_t>(i);
    if (up > 0) p.indices.insert(p.indices.end(), {centre, a + 1, a});
    else p.indices.insert(p.indices.end(), {centre, a, a + 1});
  }
}
}  // namespace

Primitive make_torus(float ring_radius, float tube_radius, int ring_segments, int tube_segments) {
  Primitive p;
  for (int i = 0; i <= ring_segments; ++i) {
    const float u = kTau * static_cast<float>(i) / static_cast<float>(ring_segments);
    const glm::vec3 dir(std::cos(u), std::sin(u), 0.0f);
    for (int j = 0; j <= tube_segments; ++j) {
      const float v = kTau * static_cast<float>(j) / static_cast<float>(tube_segments);
      const glm::vec3 n = std::cos(v) * dir + std::sin(v) * glm::vec3(0, 0, 1);
      p.vertices.push_back({ring_radius * dir + tube_radius * n, n});
    }
  }
  const auto row = static_cast<std::uint32_t>(tube_segments + 1);
  for (int i = 0; i < ring_segments; ++i)
    for (int j = 0; j < tube_segments; ++j) {
      const std::uint32_t a = static_cast<std::uint32_t>(i) * row + static_cast<std::uint32_t>(j);
      add_quad(p, a, a + row, a + row + 1, a + 1);
    }
  return p;
}

Primitive make_cylinder(int segments) {
  Primitive p;
  for (int i = 0; i <= segments; ++i) {
    const float t = kTau * static_cast<float>(i) / static_cast<float>(segments);
    const glm::vec3 n(std::cos(t), 0.0f, std::sin(t));
    p.vertices.push_back({{n.x, 0.0f, n.z}, n});
    p.vertices.push_back({{n.x, 1.0f, n.z}, n});
  }
  for (int i = 0; i < segments; ++i) {
    const auto a = static_cast<std::uint32_t>(2 * i);
    add_quad(p, a, a + 1, a + 3, a + 2);
  }
  add_cap(p, segments, 0.0f, -1.0f);
  add_cap(p, segments, 1.0f, 1.0f);
  return p;
}

Primitive make_cone(int segments) {
  Primitive p;
  const float slope = 1.0f / std::sqrt(2.0f);  // 45-degree cone: normal tilts up by half
  for (int i = 0; i <= segments; ++i) {
    const float t = kTau * static_cast<float>(i) / static_cast<float>(segments);
    const glm::vec3 n = glm::normalize(glm::vec3(std::cos(t) * slope, slope, std::sin(t) * slope));
    p.vertices.push_back({{std::cos(t), 0.0f, std::sin(t)}, n});
    p.vertices.push_back({{0.0f, 1.0f, 0.0f}, n});
  }
  for (int i = 0; i < segments; ++i) {
    const auto a = static_cast<std::uint32_t>(2 * i);
    p.indices.insert(p.indices.end(), {a, a + 1, a + 2});
  }
  add_cap(p, segments, 0.0f, -1.0f);
  return p;
}

Primitive make_sphere(int rings, int segments) {
  Primitive p;
  for (int i = 0; i <= rings; ++i) {
    const float phi = kTau * 0.5f * static_cast<float>(i) / static_cast<float>(rings);
    for (int j = 0; j <= segments; ++j) {
      const float t = kTau * static_cast<float>(j) / static_cast<float>(segments);
      const glm::vec3 n(std::sin(phi) * std::cos(t), std::cos(phi), std::sin(phi) * std::sin(t));
      p.vertices.push_back({n, n});
    }
  }
  const auto row = static_cast<std::uint32_t>(segments + 1);
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const std::uint32_t a = static_cast<std::uint32_t>(i) * row + static_cast<std::uint32_t>(j);
      add_quad(p, a, a + 1, a + row + 1, a + row);
    }
  return p;
}

}  // namespace gd
