#include "app/screen/scene_geometry.h"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

#include "app/screen/palette.h"
#include "app/state/drag.h"
#include "core/arcball.h"
#include "core/axis_angle.h"

namespace gd {

glm::vec4 dim(glm::vec4 c, float k) { return {glm::vec3(c) * k, c.a}; }

namespace {

// Columns x, y, z of a rotation that takes local +Y to `dir` (dir unit length).
glm::mat4 align_y(const glm::vec3& dir) {
  const glm::vec3 helper = std::fabs(dir.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  const glm::vec3 x = glm::normalize(glm::cross(helper, dir));
  const glm::vec3 z = glm::cross(x, dir);
  return glm::mat4(glm::vec4(x, 0), glm::vec4(dir, 0), glm::vec4(z, 0), glm::vec4(0, 0, 0, 1));
}

// A rod along `dir` from distance `from` to `to`, of radius `radius`, under `frame`.
DrawItem rod(const glm::mat4& frame, const glm::vec3& dir, float from, float to, float radius,
             const glm::vec4& color) {
  glm::mat4 m = frame * glm::translate(glm::mat4(1.0f), dir * from) * align_y(dir) *
                glm::scale(glm::mat4(1.0f), glm::vec3(radius, to - from, radius));
  return {MeshId::Cylinder, m, color};
}

DrawItem ball(const glm::mat4& frame, const glm::vec3& at, float radius, const glm::vec4& color) {
  return {
      MeshId::Sphere,
      frame * glm::translate(glm::mat4(1.0f), at) * glm::scale(glm::mat4(1.0f), glm::vec3(radius)),
      color};
}

}  // namespace

// Ring k lies in the plane of its own axis and the axis of the gimbal it carries; its normal in
// its own frame is: outer a0 x a1, middle a1 x a2, inner a1 (for proper Euler orders a2 = a0,
// so the inner ring takes the plane of a0 and the third axis). At zero angles the three rings of
// a Tait-Bryan order are mutually perpendicular; at lock two of them are coplanar.
glm::vec3 ring_normal(const EulerOrder& o, int k) {
  const glm::vec3 a0 = axis_vector(o.axes[0]), a1 = axis_vector(o.axes[1]),
                  a2 = axis_vector(o.axes[2]);
  if (k == 0) return glm::normalize(glm::cross(a0, a1));
  if (k == 1) return glm::normalize(glm::cross(a1, a2));
  return a1;
}

// Arrow from the origin along `dir` (not necessarily unit: a drifted matrix shows as a longer or
// shorter, skewed arrow), shaft radius r.
void add_arrow(FrameData& f, const glm::mat4& frame, const glm::vec3& dir, float length, float r,
               const glm::vec4& color) {
  const float head = 0.12f;
  f.items.push_back(rod(frame, dir, 0.0f, length - head, r, color));
  f.items.push_back({MeshId::Cone,
                     frame * glm::translate(glm::mat4(1.0f), dir * (length - head)) * align_y(dir) *
                         glm::scale(glm::mat4(1.0f), glm::vec3(r * 2.6f, head, r * 2.6f)),
                     color});
}

std::string gimbal_key(int k) { return "gimbal " + std::to_string(k); }

void add_rings(FrameData& f, const DemoState& s) {
  const EulerOrder& o = s.order;
  const LockInfo lock = lock_info(o, s.angles);
  static constexpr MeshId kRing[3] = {MeshId::RingOuter, MeshId::RingMiddle, MeshId::RingInner};
  static constexpr MeshId kHalo[3] = {MeshId::HaloOuter, MeshId::HaloMiddle, MeshId::HaloInner};
  for (int k = 0; k < 3; ++k) {
    const glm::mat4 frame(gimbal_frame(o, s.angles, static_cast<Gimbal>(k)));
    const glm::vec3 axis = axis_vector(o.axes[k]);
    const glm::vec3 n = ring_normal(o, k);
    // Torus space: X = the ring's own axle, Z = its normal.
    const glm::mat4 basis(glm::vec4(axis, 0), glm::vec4(glm::cross(n, axis), 0), glm::vec4(n, 0),
                          glm::vec4(0, 0, 0, 1));
    const glm::vec4 color = palette::axis(o.axes[k]);
    f.items.push_back({kRing[k], frame * basis, color});
    // The locked pair (outer and inner: their axes line up) gets a yellow halo near lock.
    if (lock.near && k != 1)
      f.items.push_back({kHalo[k], frame * basis, glm::vec4(glm::vec3(palette::kLock), 0.8f)});
    // The ring the cursor is over, or that is being dragged.
    if (s.hover == static_cast<Gimbal>(k))
      f.items.push_back({kHalo[k], frame * basis, palette::kHover});
    // Axle: from this ring out to the ring (or, for the outer, the stand) that holds it.
    const float inner_r = kRingRadius[k];
    const float outer_r = k == 0 ? kStandRadius : kRingRadius[k - 1];
    for (float side : {1.0f, -1.0f}) {
      f.items.push_back(rod(frame, side * axis, inner_r - 0.01f, outer_r + 0.01f, 0.014f, color));
      f.items.push_back(ball(frame, side * axis * inner_r, 0.035f, color));
    }
    Label letter{glm::vec3(frame * glm::vec4(axis * (outer_r + 0.06f), 1.0f)),
                 std::string(1, axis_letter(o.axes[k])), color, 0.0f};
    letter.names = gimbal_key(k);
    f.labels.push_back(letter);
  }
  // The stand the outer axle turns in.
  const glm::vec3 a0 = axis_vector(o.axes[0]);
  for (float side : {1.0f, -1.0f})
    f.items.push_back(ball(glm::mat4(1.0f), side * a0 * kStandRadius, 0.05f,
                           dim(palette::axis(o.axes[0]), 0.8f)));
  if (lock.near) {
    // The direction no gimbal can turn about: a yellow line through the centre, its one head
    // and its label on the side of LockInfo::lost, the direction the HUD prints.
    add_arrow(f, glm::mat4(1.0f), lock.lost, 1.35f, 0.016f, palette::kLock);
    f.items.push_back(
        rod(glm::mat4(1.0f), -lock.lost, 0.0f, 1.35f - 0.12f, 0.016f, palette::kLock));
    f.labels.push_back({lock.lost * 1.45f, "lost", palette::kLock, 0.0f});
  }
}

void add_drag_arc(FrameData& f, const Drag& d) {
  // The arc from the grabbed point to the one under the cursor on the arcball's sphere.
  Tube t;
  t.radius = 0.012f;
  t.color = palette::kArc;
  const glm::dquat turn = arcball_turn(d.p0, d.p1);
  const AxisAngle aa = axis_angle(turn);
  const int n = std::max(2, static_cast<int>(aa.degrees / 3.0) + 2);
  for (int i = 0; i < n; ++i) {
    const double a = aa.degrees * i / (n - 1);
    const glm::dquat q = glm::angleAxis(glm::radians(a), aa.axis);
    t.points.push_back(glm::vec3(q * d.p0 * kArcballRadius));
  }
  f.tubes.push_back(t);
  f.items.push_back(ball(glm::mat4(1.0f), glm::vec3(d.p0 * kArcballRadius), 0.03f, palette::kArc));
  f.items.push_back(ball(glm::mat4(1.0f), glm::vec3(d.p1 * kArcballRadius), 0.04f, palette::kArc));
}

bool aircraft_alone(const DemoState& s, Mode shown) {
  return shown != Mode::Euler && !s.vector && s.ghosts.empty();
}

BodySizes body_sizes(const DemoState& s, Mode shown) {
  return aircraft_alone(s, shown) ? kFreeBody : kGimbalBody;
}

std::string body_axis_letter(Axis a) {
  return std::string(1, static_cast<char>(axis_letter(a) + ('a' - 'A')));
}

void add_body_axes(FrameData& f, const glm::mat3& orientation, float length, bool unit_marks) {
  const glm::mat4 r(orientation);
  constexpr float kHead = 0.12f, kShaft = 0.018f;
  for (Axis a : {Axis::X, Axis::Y, Axis::Z}) {
    const glm::vec3 dir = axis_vector(a);
    add_arrow(f, r, dir, length, kShaft, palette::axis(a));
    // Where the shaft of a unit-length column ends (its head's base), on the column's own line:
    // a longer column's arrow runs on past the ring, a shorter one's stops before it. On the
    // same line, so the view foreshortens both alike.
    if (unit_marks) {
      const glm::vec3 col = glm::normalize(orientation * dir);
      f.items.push_back(rod(glm::mat4(1.0f), col, length - kHead - 0.03f, length - kHead,
                            2.4f * kShaft, palette::kText));
    }
    f.labels.push_back({glm::vec3(r * glm::vec4(dir * (length + 0.1f), 1.0f)), body_axis_letter(a),
                        palette::axis(a), 0.0f});
  }
}

void add_world(FrameData& f, float length) {
  // World axes: thin lines through the origin, labelled at the positive end.
  for (Axis a : {Axis::X, Axis::Y, Axis::Z}) {
    const glm::vec3 d = axis_vector(a);
    const glm::vec4 c = dim(palette::axis(a), 0.85f);
    f.lines.push_back({-d * length, dim(c, 0.45f)});
    f.lines.push_back({glm::vec3(0.0f), dim(c, 0.45f)});
    f.lines.push_back({glm::vec3(0.0f), c});
    f.lines.push_back({d * length, c});
    f.labels.push_back({d * (length + 0.07f), std::string("+") + axis_letter(a), c, 0.0f});
  }
  // Ground grid below everything, so up is obvious.
  constexpr float kY = -1.45f, kHalf = 4.0f, kStep = 0.5f;
  for (float t = -kHalf; t <= kHalf + 1e-4f; t += kStep) {
    const glm::vec4 c = std::fabs(t) < 1e-4f ? dim(palette::kGrid, 1.5f) : palette::kGrid;
    f.lines.push_back({{t, kY, -kHalf}, c});
    f.lines.push_back({{t, kY, kHalf}, c});
    f.lines.push_back({{-kHalf, kY, t}, c});
    f.lines.push_back({{kHalf, kY, t}, c});
  }
}

// A nose trail as one tube through its points (at most kMaxSegments, evenly thinned), with a
// ball where it starts and a smaller one where it ends.
void add_trail(FrameData& f, const std::vector<glm::vec3>& pts, const glm::vec4& color,
               float radius) {
  constexpr size_t kMaxSegments = 360;
  if (pts.size() < 2) return;
  const size_t stride = (pts.size() - 1 + kMaxSegments - 1) / kMaxSegments;
  Tube tube{{}, radius, color};
  for (size_t i = 0;; i += stride) {
    tube.points.push_back(pts[std::min(i, pts.size() - 1)]);
    if (i >= pts.size() - 1) break;
  }
  f.items.push_back(ball(glm::mat4(1.0f), pts.front(), radius * 2.2f, color));
  f.items.push_back(ball(glm::mat4(1.0f), pts.back(), radius, color));
  f.tubes.push_back(std::move(tube));
}

void add_ghosts(FrameData& f, const DemoState& s) {
  for (const Ghost& g : s.ghosts) {
    const glm::mat4 at = glm::translate(glm::mat4(1.0f), g.at);
    // Beside the aircraft a ghost is solid enough to read; over it, it stays see-through.
    glm::vec4 color = palette::kGhost;
    if (glm::length(g.at) > 1.0f) color.a = 0.6f;
    f.items.push_back(
        {MeshId::Model,
         at * glm::mat4(g.r) * glm::scale(glm::mat4(1.0f), glm::vec3(kGimbalBody.aircraft)),
         color});
    if (!g.label.empty())
      f.labels.push_back({g.at + glm::vec3(0.0f, -0.72f, 0.0f), g.label, palette::kText, 0.0f});
  }
}

}  // namespace gd
