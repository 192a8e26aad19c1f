#include "app/screen/stage.h"

#include <glm/gtc/matrix_transform.hpp>

#include "app/screen/hud.h"
#include "app/screen/palette.h"
#include "app/screen/scene_geometry.h"
#include "app/state/drag.h"
#include "core/angles.h"

namespace gd {

namespace {

// What the camera must keep in the free rectangle: the stage (rings, stand, arrows and their
// letters in any orientation: `radius` from the origin), the letters farther out (the world
// axes'), the ghosts, and the vector's arrows.
std::vector<Keep> keep_list(const FrameData& f, const DemoState& s, const FontFace& font,
                            float label_em, float radius) {
  const TextMetrics m = font.metrics(label_em);
  const float margin = 0.5f * m.measure("lost") + 2.0f;
  std::vector<Keep> keep = {{glm::vec3(0.0f), radius, glm::vec4(margin, m.em, margin, m.em)}};
  for (const Label& l : f.labels)
    if (glm::length(l.world) > radius) keep.push_back({l.world, 0.0f, label_box(l, font)});
  if (s.mode == Mode::Complex) return keep;
  for (const Ghost& g : s.ghosts) keep.push_back({g.at, kGhostRadius, glm::vec4(0.0f)});
  return keep;
}

// The bounds on screen of the circle about the origin of radius `radius` spanned by the unit
// vectors e1 and e2.
Rect circle_rect(const FrameData& f, float radius, const glm::vec3& e1, const glm::vec3& e2) {
  const glm::mat4 vp = f.proj * f.view;
  Rect r{1e9f, 1e9f, -1e9f, -1e9f};
  for (int i = 0; i < 256; ++i) {
    const float a = 6.2831853f * static_cast<float>(i) / 256.0f;
    glm::vec2 at;
    if (!to_pixels(vp, f.width, f.height, radius * (std::cos(a) * e1 + std::sin(a) * e2), at))
      continue;
    r = {std::min(r.l, at.x), std::min(r.t, at.y), std::max(r.r, at.x), std::max(r.b, at.y)};
  }
  return r;
}

// A ring's rectangle on screen: the bounds of its circle's projection, grown by the tube.
Rect ring_rect(const FrameData& f, const DemoState& s, int k) {
  const glm::mat3 frame = gimbal_frame(s.order, s.angles, static_cast<Gimbal>(k));
  const glm::vec3 n = glm::normalize(frame * ring_normal(s.order, k));
  const glm::vec3 e1 = glm::normalize(
      glm::cross(n, std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
  const glm::vec3 e2 = glm::cross(n, e1);
  const Rect r = circle_rect(f, kRingRadius[k], e1, e2);
  // The tube's half width on screen, from the stage sphere's scale: a pixel or two.
  const Rect whole =
      sphere_rect(f.view, f.proj, f.width, f.height, glm::vec3(0.0f), kRingRadius[k]);
  const float tube = kRingTube * whole.width() / (2.0f * kRingRadius[k]);
  return r.inset(-tube);
}

// The labels' places on screen, and every item's rectangle.
class Placer {
 public:
  Placer(FrameData& f, const std::string& prefix) : f_(f), prefix_(prefix) {}
  void labels(const FontFace& font) {
    const glm::mat4 vp = f_.proj * f_.view;
    for (Label& l : f_.labels) {
      l.shown = to_pixels(vp, f_.width, f_.height, l.world, l.at);
      if (!l.shown) continue;
      const glm::vec4 box = label_box(l, font);
      f_.placed.push_back({prefix_ + "label " + l.text,
                           {l.at.x - box.x, l.at.y - box.y, l.at.x + box.z, l.at.y + box.w}});
    }
  }
  Rect bounds(const glm::vec3& c, float r) const {
    return sphere_rect(f_.view, f_.proj, f_.width, f_.height, c, r);
  }
  void add(const std::string& name, const Rect& q) {
    f_.placed.push_back({prefix_ + name, {q.l, q.t, q.r, q.b}});
  }
  void sphere(const std::string& name, const glm::vec3& c, float r) { add(name, bounds(c, r)); }
  // An arrow from the origin to `tip`: the spheres along it.
  void arrow(const std::string& name, const glm::vec3& tip) {
    add(name, bounds(tip * 0.25f, 0.3f * glm::length(tip) + 0.06f)
                  .united(bounds(tip * 0.75f, 0.3f * glm::length(tip) + 0.06f)));
  }

 private:
  FrameData& f_;
  std::string prefix_;
};

void place_items(FrameData& f, const DemoState& s, Mode shown, const FontFace& font,
                 const std::string& prefix) {
  Placer p(f, prefix);
  p.labels(font);
  if (shown == Mode::Complex) {
    p.sphere("complex plane", glm::vec3(0.0f), complex_plane_radius(s.z));
    // |z| = 1, in the plane of Re (x) and Im (y): the circle the lecture's unit numbers lie on.
    p.add("unit circle", circle_rect(f, 1.0f, glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)));
    p.sphere("figure", glm::vec3(0.0f), 0.9f * kGhostRadius * static_cast<float>(std::abs(s.z)));
    return;
  }
  p.sphere("aircraft", glm::vec3(0.0f), kGhostRadius);
  if (shown == Mode::Euler) {
    p.sphere("gimbal", glm::vec3(0.0f), kStageRadius);
    for (int k = 0; k < 3; ++k) p.add(ring_item_name(static_cast<Gimbal>(k)), ring_rect(f, s, k));
    const LockInfo lock = lock_info(s.order, s.angles);
    if (lock.near)
      p.add("lost arrow",
            p.bounds(lock.lost * 0.7f, 0.72f).united(p.bounds(-lock.lost * 0.7f, 0.72f)));
  } else {
    p.sphere("body axes", glm::vec3(0.0f), 1.0f);
    p.sphere("rotation axis", glm::vec3(0.0f), 1.32f);
  }
  for (size_t i = 0; i < s.ghosts.size(); ++i)
    p.sphere("ghost " + std::to_string(i + 1), s.ghosts[i].at, kGhostRadius);
  if (s.vector) {
    const glm::vec3 v = glm::normalize(glm::vec3(*s.vector)) *
                        std::min(static_cast<float>(glm::length(*s.vector)), kVectorDrawn);
    p.arrow("vector v", v);
    p.arrow("vector v'", s.orientation_quat_in(shown) * v);
  }
}

void add_3d_content(FrameData& f, const DemoState& s, Mode shown) {
  add_world(f);
  const glm::mat3 orientation = s.orientation_in(shown);
  // Scaled from a largest extent of 1 to 1.1: a typical aircraft still clears the inner ring.
  f.items.push_back({MeshId::Model,
                     glm::mat4(orientation) * glm::scale(glm::mat4(1.0f), glm::vec3(1.1f)),
                     glm::vec4(1.0f)});
  if (shown == Mode::Euler) {
    add_rings(f, s);
  } else {
    add_body_axes(f, orientation);
    add_axis_angle(f, axis_angle_rotation(s, shown));
  }
  add_ghosts(f, s);
  const bool euler = shown == Mode::Euler;
  add_trail(f, euler ? s.trail_stack : s.trail_model,
            euler ? palette::kTrailStack : palette::kTrailModel, 0.016f);
  // Each half of a split view shows the other half's path too, thinner and dimmer.
  if (s.mode == Mode::Split)
    add_trail(f, euler ? s.trail_model : s.trail_stack,
              dim(euler ? palette::kTrailModel : palette::kTrailStack, 0.7f), 0.008f);
  if (s.vector) add_vector(f, *s.vector, s.orientation_quat_in(shown));
  if (s.drag && !s.drag->ring && s.drag->mode == shown) add_drag_arc(f, *s.drag);
}

}  // namespace

glm::mat4 camera_view(const Camera& c, double distance) {
  const double yaw = deg_to_rad(c.yaw_deg), pitch = deg_to_rad(c.pitch_deg);
  const glm::vec3 eye(static_cast<float>(distance * std::sin(yaw) * std::cos(pitch)),
                      static_cast<float>(distance * std::sin(pitch)),
                      static_cast<float>(distance * std::cos(yaw) * std::cos(pitch)));
  return glm::lookAt(eye, glm::vec3(0.0f), glm::vec3(0, 1, 0));
}

void add_stage(FrameData& f, const DemoState& s, Mode shown, const FontFace& font, float label_em,
               float min_em, const Rect& free, const std::string& prefix) {
  // The complex plane is seen from the front, whatever the orbit camera does.
  const bool plane = shown == Mode::Complex;
  const Camera camera = plane ? Camera{0.0, 0.0, kStageFramingDistance} : s.camera;
  float radius = kStageRadius;
  if (plane) {
    add_complex_plane(f, s.z);
    radius = complex_plane_radius(s.z);
  } else {
    add_3d_content(f, s, shown);
    if (s.vector) radius = std::max(radius, kVectorDrawn + 0.05f);
  }
  // Labels at their size, or at the smallest legible one where that does not fit (a long ghost
  // label at a large HUD size on a small screen).
  const glm::mat4 framing = camera_view(camera, kStageFramingDistance);
  bool fits = false;
  for (float size : {label_em, min_em}) {
    for (Label& l : f.labels) l.size_px = size;
    f.proj = framed_projection(framing, kStageFovDeg, f.width, f.height, free,
                               keep_list(f, s, font, size, radius), &fits);
    if (fits) break;
  }
  f.view = camera_view(camera, camera.distance);
  place_items(f, s, shown, font, prefix);
}

}  // namespace gd
