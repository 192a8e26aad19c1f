#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "app/screen/claims.h"
#include "app/screen/palette.h"
#include "app/screen/scene_geometry.h"
#include "core/axis_angle.h"

namespace gd {

namespace {

// A polyline as GL_LINES pairs.
void add_polyline(FrameData& f, const std::vector<glm::vec3>& pts, const glm::vec4& color) {
  for (size_t i = 1; i < pts.size(); ++i) {
    f.lines.push_back({pts[i - 1], color});
    f.lines.push_back({pts[i], color});
  }
}

std::string degrees_text(double d) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f\xc2\xb0", d);
  return buf;
}

}  // namespace

glm::vec3 vector_drawn(const glm::dvec3& v) {
  return glm::normalize(glm::vec3(v)) * std::min(static_cast<float>(glm::length(v)), kVectorDrawn);
}

void add_vector(FrameData& f, const glm::dvec3& v, const glm::quat& q) {
  const glm::vec3 dir = glm::normalize(glm::vec3(v));
  const float length = std::min(static_cast<float>(glm::length(v)), kVectorDrawn);
  const glm::vec3 from = vector_drawn(v), to = q * from;
  add_arrow(f, glm::mat4(1.0f), dir, length, 0.02f, palette::kText);
  add_arrow(f, glm::mat4(1.0f), glm::normalize(to), length, 0.02f, palette::kTrailModel);
  add_polyline(f, vector_arc(v, q, 48), dim(palette::kTrailModel, 0.8f));
  f.labels.push_back({from * 1.1f, "v", palette::kText, 0.0f});
  f.labels.push_back({to * 1.1f, "v'", palette::kTrailModel, 0.0f});
}

std::vector<glm::vec3> vector_arc(const glm::dvec3& v, const glm::quat& q, int segments) {
  // The path v takes to v' as the rotation grows from none to q: about q's axis.
  std::vector<glm::vec3> arc;
  const glm::vec3 from = vector_drawn(v);
  for (int i = 0; i <= segments; ++i)
    arc.push_back(glm::slerp(glm::quat(1, 0, 0, 0), q, static_cast<float>(i) / segments) * from);
  return arc;
}

std::optional<AngleArc> angle_arc(const glm::quat& q, const BodySizes& sizes) {
  const AxisAngle aa = axis_angle(glm::dquat(q.w, q.x, q.y, q.z));
  if (aa.degrees < kNoRotationDegrees) return std::nullopt;  // the identity: no axis to show
  AngleArc a{glm::vec3(aa.axis), aa.degrees, {}};
  // In the plane across the axis, from a direction across it.
  const glm::vec3 helper = std::fabs(a.axis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  const glm::vec3 u = glm::normalize(glm::cross(a.axis, helper)) * sizes.arc;
  const int n = std::max(2, static_cast<int>(aa.degrees / 4.0));
  for (int i = 0; i <= n; ++i)
    a.arc.push_back(glm::angleAxis(glm::radians(static_cast<float>(aa.degrees) * i / n), a.axis) *
                    u);
  return a;
}

void add_axis_angle(FrameData& f, const glm::quat& q, const BodySizes& sizes) {
  const std::optional<AngleArc> a = angle_arc(q, sizes);
  if (!a) return;
  const glm::vec3 axis = a->axis;
  const std::vector<glm::vec3>& arc = a->arc;
  const glm::vec4 color = palette::kLock;
  f.lines.push_back({-axis * sizes.rotation_axis, dim(color, 0.6f)});
  f.lines.push_back({axis * sizes.rotation_axis, color});
  add_polyline(f, arc, color);
  add_arrow(f, glm::mat4(1.0f), axis, sizes.rotation_axis, 0.012f, color);
  f.labels.push_back({arc.back() * 1.25f, degrees_text(a->degrees), color, 0.0f});
}

void add_complex_plane(FrameData& f, const Complex& z) {
  const float r = kComplexPlaneRadius - 0.05f;
  const glm::vec4 axis_color = palette::kDim;
  // An axis runs on past the disc to a z beyond it, on z's side only.
  const float re = static_cast<float>(z.real()), im = static_cast<float>(z.imag());
  f.lines.push_back({{std::min(-r, re), 0, 0}, axis_color});
  f.lines.push_back({{std::max(r, re), 0, 0}, axis_color});
  f.lines.push_back({{0, std::min(-r, im), 0}, axis_color});
  f.lines.push_back({{0, std::max(r, im), 0}, axis_color});
  for (float radius : {1.0f, 2.0f}) {
    if (radius >= r) continue;  // |z| = 2 only where the plane reaches it
    std::vector<glm::vec3> circle;
    for (int i = 0; i <= 96; ++i) {
      const float t = 2.0f * 3.14159265f * static_cast<float>(i) / 96.0f;
      circle.push_back({radius * std::cos(t), radius * std::sin(t), 0.0f});
    }
    add_polyline(f, circle, radius == 1.0f ? palette::kText : dim(palette::kDim, 0.7f));
  }
  f.labels.push_back({{r + 0.15f, 0, 0}, "Re", axis_color, 0.0f});
  f.labels.push_back({{0, r + 0.15f, 0}, "Im", axis_color, 0.0f});
  f.labels.push_back({{1.08f, -0.14f, 0}, "1", axis_color, 0.0f});
  f.labels.push_back({{0.12f, 1.1f, 0}, "i", axis_color, 0.0f});
  // The figure: the aircraft from above (nose to +Re at arg 0, canopy to the viewer), turned by
  // arg z and scaled by |z|: multiplying by z is that rotation and that scale.
  const float length = static_cast<float>(std::abs(z)), angle = static_cast<float>(std::arg(z));
  const glm::mat4 from_above(glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 1, 0), glm::vec4(1, 0, 0, 0),
                             glm::vec4(0, 0, 0, 1));
  f.items.push_back({MeshId::Model,
                     glm::rotate(glm::mat4(1.0f), angle, glm::vec3(0, 0, 1)) *
                         glm::scale(glm::mat4(1.0f), glm::vec3(kFigureSize * length)) * from_above,
                     glm::vec4(1.0f)});
  if (length > 0.15f) {
    const glm::vec3 dir(std::cos(angle), std::sin(angle), 0.0f);
    add_arrow(f, glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 0.05f)), dir, length, 0.022f,
              palette::kTrailModel);
    f.labels.push_back({dir * (length + 0.18f), "z", palette::kTrailModel, 0.0f});
  }
}

}  // namespace gd
