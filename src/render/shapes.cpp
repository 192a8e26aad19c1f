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

namespace {

// A unit vector perpendicular to `t`.
glm::vec3 any_perpendicular(const glm::vec3& t) {
  const glm::vec3 other = std::fabs(t.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(t, other));
}

std::vector<glm::vec3> distinct_points(const std::vector<glm::vec3>& path) {
  std::vector<glm::vec3> pts;
  for (const glm::vec3& p : path)
    if (pts.empty() || glm::distance(pts.back(), p) > 1e-6f) pts.push_back(p);
  return pts;
}

}  // namespace

Primitive make_tube(const std::vector<glm::vec3>& path, float radius, int sides) {
  Primitive p;
  const std::vector<glm::vec3> pts = distinct_points(path);
  if (pts.size() < 2 || sides < 3) return p;
  const size_t n = pts.size();
  glm::vec3 normal(0.0f);
  for (size_t i = 0; i < n; ++i) {
    // The tangent at a joint halves the bend; at the ends it is the end segment's direction.
    const glm::vec3 in = i > 0 ? glm::normalize(pts[i] - pts[i - 1]) : glm::vec3(0.0f);
    const glm::vec3 out = i + 1 < n ? glm::normalize(pts[i + 1] - pts[i]) : glm::vec3(0.0f);
    glm::vec3 t = in + out;
    t = glm::length(t) > 1e-6f ? glm::normalize(t) : (i > 0 ? in : out);
    // Parallel transport: the last ring's normal, made perpendicular to the new tangent.
    normal = i == 0 ? any_perpendicular(t) : normal - glm::dot(normal, t) * t;
    if (glm::length(normal) < 1e-4f) normal = any_perpendicular(t);
    normal = glm::normalize(normal);
    const glm::vec3 binormal = glm::cross(t, normal);
    for (int k = 0; k < sides; ++k) {
      const float a = kTau * static_cast<float>(k) / static_cast<float>(sides);
      const glm::vec3 dir = std::cos(a) * normal + std::sin(a) * binormal;
      p.vertices.push_back({pts[i] + radius * dir, dir});
    }
  }
  const auto at = [&](size_t ring, int k) {
    return static_cast<std::uint32_t>(ring * static_cast<size_t>(sides) +
                                      static_cast<size_t>(k % sides));
  };
  // Counter-clockwise seen from outside: the mesh shader's two-sided lighting keys on that.
  for (size_t i = 0; i + 1 < n; ++i)
    for (int k = 0; k < sides; ++k)
      add_quad(p, at(i, k), at(i, k + 1), at(i + 1, k + 1), at(i + 1, k));
  return p;
}

}  // namespace gd
