#include "app/state/drag.h"

#include <cmath>
#include <cstdio>

#include "app/screen/scene_geometry.h"
#include "app/screen/stage.h"
#include "core/angles.h"
#include "core/arcball.h"
#include "core/axis_angle.h"
#include "core/stack_follow.h"

namespace gd {

namespace {

// Half the side of the view square in tangent units (x / depth): the stage's angular radius
// from the framing distance.
double half_side() { return std::tan(std::asin(kStageRadius / kStageFramingDistance)); }

// What a drag grabs: in split view the stack half (the view whose points a `drag` line gives);
// the quaternion half is left as it was, so that the two can be compared after.
Mode stack_mode_of(const DemoState& s) { return s.mode == Mode::Split ? Mode::Euler : s.mode; }

glm::dvec2 to_tangent(const glm::dvec2& at) {
  const double t = half_side();
  return {(2.0 * at.x - 1.0) * t, (1.0 - 2.0 * at.y) * t};
}

struct Eye {
  glm::dmat4 view;
  glm::dmat3 to_world;  // view-space directions to world
  glm::dvec3 pos;
};

Eye eye_of(const Camera& c) {
  Eye e;
  e.view = glm::dmat4(camera_view(c, c.distance));
  const glm::dmat4 inv = glm::inverse(e.view);
  e.to_world = glm::dmat3(inv);
  e.pos = glm::dvec3(inv[3]);
  return e;
}

struct RingHit {
  Gimbal ring = Gimbal::Outer;
  glm::dvec3 point{0.0};  // on the ring's circle, world
  double along = 0.0;     // distance along the ray
};

// The ring whose drawn tube (widened to the hover halo's) the ray through `at` meets first.
std::optional<RingHit> pick_ring(const DemoState& s, const glm::dvec2& at) {
  if (stack_mode_of(s) != Mode::Euler) return std::nullopt;
  const Eye e = eye_of(s.camera);
  const glm::dvec2 t = to_tangent(at);
  const glm::dvec3 dir = glm::normalize(e.to_world * glm::dvec3(t.x, t.y, -1.0));
  std::optional<RingHit> best;
  // 720 points a circle: 0.01 world units apart at most, a fifth of the halo's radius; the
  // point nearest the ray is then refined on the exact circle.
  constexpr int kSamples = 720;
  constexpr double kStep = 2.0 * kPi / kSamples;
  for (int k = 0; k < 3; ++k) {
    const glm::dmat3 frame(gimbal_frame(s.order, s.angles, static_cast<Gimbal>(k)));
    const glm::dvec3 n = glm::normalize(frame * glm::dvec3(ring_normal(s.order, k)));
    const glm::dvec3 e1 = glm::normalize(
        glm::cross(n, std::fabs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
    const glm::dvec3 e2 = glm::cross(n, e1);
    const double r = kRingRadius[k];
    const auto point = [&](double a) { return r * (std::cos(a) * e1 + std::sin(a) * e2); };
    const auto miss = [&](double a) {
      const glm::dvec3 c = point(a);
      return glm::length(c - e.pos - glm::dot(c - e.pos, dir) * dir);
    };
    // Of the samples inside the halo tube, those of the crossing nearest the camera (within a
    // tube's width of the nearest along the ray), and of them the one nearest the ray.
    double nearest_along = 1e300;
    for (int i = 0; i < kSamples; ++i) {
      const glm::dvec3 c = point(i * kStep);
      const double along = glm::dot(c - e.pos, dir);
      if (along > 0.0 && miss(i * kStep) <= kHaloTube)
        nearest_along = std::min(nearest_along, along);
    }
    if (nearest_along == 1e300) continue;
    double a_best = 0.0, d_best = 1e300;
    for (int i = 0; i < kSamples; ++i) {
      const double along = glm::dot(point(i * kStep) - e.pos, dir), d = miss(i * kStep);
      if (d <= kHaloTube && along <= nearest_along + 2.0 * kHaloTube && d < d_best) {
        d_best = d;
        a_best = i * kStep;
      }
    }
    // Golden-section search for the nearest point within a sample either side.
    double lo = a_best - kStep, hi = a_best + kStep;
    for (int it = 0; it < 40; ++it) {
      const double m1 = hi - 0.618 * (hi - lo), m2 = lo + 0.618 * (hi - lo);
      (miss(m1) < miss(m2) ? hi : lo) = miss(m1) < miss(m2) ? m2 : m1;
    }
    const glm::dvec3 c = point(0.5 * (lo + hi));
    const double along = glm::dot(c - e.pos, dir);
    if (!best || along < best->along) best = RingHit{static_cast<Gimbal>(k), c, along};
  }
  return best;
}

void set_note_for_refusal(DemoState& s, const Drag& d, const StackFollow& f) {
  // Tenths of a degree: below that the stack did the turn as asked (to the HUD's precision).
  if (f.least_share >= 1.0 || f.missed_deg < 0.05) return;
  const LockInfo lock = lock_info(s.order, d.angles0);
  char buf[220];
  std::snprintf(buf, sizeof buf,
                "the stack cannot turn about the lost direction (%.2f, %.2f, %.2f): %.1f of the "
                "%.1f\xc2\xb0 asked not done; gimbal rates capped at %.0fx the hand's",
                static_cast<double>(lock.lost.x), static_cast<double>(lock.lost.y),
                static_cast<double>(lock.lost.z), f.missed_deg, d.asked_deg, kFollowRateCap);
  s.note = buf;
}

}  // namespace

std::string ring_item_name(Gimbal g) {
  static constexpr const char* kNames[3] = {"ring outer", "ring middle", "ring inner"};
  return kNames[static_cast<int>(g)];
}

bool view_point_of(const Camera& c, const glm::dvec3& world, glm::dvec2& out) {
  const glm::dvec4 v = glm::dmat4(camera_view(c, c.distance)) * glm::dvec4(world, 1.0);
  if (v.z >= 0.0) return false;
  const double t = half_side();
  out = {0.5 + v.x / -v.z / (2.0 * t), 0.5 - v.y / -v.z / (2.0 * t)};
  return true;
}

glm::dvec2 view_point_at(const FrameData& f, const glm::dvec2& pixel) {
  const double nx = 2.0 * pixel.x / f.width - 1.0, ny = 1.0 - 2.0 * pixel.y / f.height;
  const glm::dvec4 v = glm::inverse(glm::dmat4(f.proj)) * glm::dvec4(nx, ny, 0.5, 1.0);
  // The tangent of the view-space direction (x / depth, y / depth), then view units.
  const double t = half_side();
  return {0.5 + v.x / -v.z / (2.0 * t), 0.5 - v.y / -v.z / (2.0 * t)};
}

glm::dvec2 pixel_at(const FrameData& f, const glm::dvec2& at) {
  const glm::dvec2 t = to_tangent(at);
  const glm::dvec4 clip = glm::dmat4(f.proj) * glm::dvec4(t.x, t.y, -1.0, 1.0);
  return {(clip.x / clip.w + 1.0) * 0.5 * f.width, (1.0 - clip.y / clip.w) * 0.5 * f.height};
}

glm::dvec3 arcball_world_point(const Camera& c, const glm::dvec2& at) {
  // The sphere's outline is a circle about the line of sight (the camera looks at the origin)
  // of tangent radius tan(asin(R / distance)).
  const double rho = std::tan(std::asin(std::min(1.0, kArcballRadius / c.distance)));
  const glm::dvec3 p = arcball_point(to_tangent(at) / rho);  // view space, z to the viewer
  return glm::normalize(eye_of(c).to_world * p);
}

std::optional<Gimbal> ring_at(const DemoState& s, const glm::dvec2& at) {
  if (const auto hit = pick_ring(s, at)) return hit->ring;
  return std::nullopt;
}

void begin_drag(DemoState& s, const glm::dvec2& at) {
  Drag d;
  d.from = d.to = at;
  d.active = true;
  d.mode = stack_mode_of(s);
  d.angles0 = s.angles;
  d.quat0 = s.quat;
  d.matrix0 = s.matrix;
  if (const auto hit = pick_ring(s, at)) {
    d.ring = hit->ring;
    // The grabbed point moves by u x P per radian of its gimbal: on screen, by this.
    const int k = static_cast<int>(hit->ring);
    const glm::dvec3 u = gimbal_axes<double>(s.order, s.angles)[k];
    constexpr double kH = 1e-4;
    glm::dvec2 a, b;
    if (view_point_of(s.camera, hit->point, a) &&
        view_point_of(s.camera, hit->point + kH * glm::cross(u, hit->point), b))
      d.ring_velocity = (b - a) / kH;
  } else {
    d.p0 = d.p1 = arcball_world_point(s.camera, at);
  }
  s.drag = d;
  s.hover = d.ring;
}

void drag_to(DemoState& s, const glm::dvec2& at) {
  if (!s.drag || !s.drag->active) return;
  Drag& d = *s.drag;
  d.to = at;
  const glm::dvec2 moved = at - d.from;
  if (d.ring) {
    // The angle whose motion of the grabbed point on screen best matches the cursor's (least
    // squares), with the floor on |g| the header explains.
    const int k = static_cast<int>(*d.ring);
    const double seen = kRingRadius[k] / (s.camera.distance * 2.0 * half_side());
    const double floor2 = 0.0625 * seen * seen;
    const double g2 = std::max(glm::dot(d.ring_velocity, d.ring_velocity), floor2);
    d.ring_degrees = rad_to_deg(glm::dot(moved, d.ring_velocity) / g2);
    s.angles = d.angles0;
    s.angles[k] = wrap_deg(d.angles0[k] + d.ring_degrees);
    return;
  }
  d.p1 = arcball_world_point(s.camera, at);
  const glm::dquat world = arcball_turn(d.p0, d.p1);
  const AxisAngle aa = axis_angle(world);
  d.asked_deg = aa.degrees;
  if (d.mode == Mode::Euler) {
    d.dq = world;
    const StackFollow f = follow_body_turn(s.order, d.angles0, aa.axis, aa.degrees, Frame::Global);
    for (int i = 0; i < 3; ++i) s.angles[i] = wrap_deg(f.angles[i]);
    d.refused_deg = f.missed_deg;
    s.note.clear();
    set_note_for_refusal(s, d, f);
    return;
  }
  // Local: the same points read in the body's axes, q0^-1 p; their arc is q0^-1 world q0.
  const glm::dquat q0 = glm::normalize(glm::dquat(d.quat0.q()));
  d.dq = s.frame == Frame::Global ? world : glm::conjugate(q0) * world * q0;
  const glm::quat dqf(d.dq);
  s.quat = d.quat0;
  s.quat.rotate(dqf, s.frame);
  s.matrix = d.matrix0;
  s.matrix.rotate(glm::mat3_cast(dqf), s.frame);
}

void end_drag(DemoState& s) {
  if (s.drag) s.drag->active = false;
  s.hover.reset();
}

}  // namespace gd
