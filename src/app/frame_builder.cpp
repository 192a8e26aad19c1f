#include "app/frame_builder.h"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

#include "app/hud.h"
#include "app/palette.h"
#include "core/angles.h"

namespace gd {

namespace {

// Split view: each half's camera is this much farther back, the scene is lowered by this much
// (NDC) below the HUD, and the HUD is this much smaller than in a single view.
constexpr double kSplitDistance = 1.6;
constexpr float kSplitLower = 0.24f;
constexpr float kSplitHudScale = 0.62f;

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
  return {MeshId::Sphere,
          frame * glm::translate(glm::mat4(1.0f), at) * glm::scale(glm::mat4(1.0f), glm::vec3(radius)),
          color};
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

glm::vec4 dim(glm::vec4 c, float k) { return {glm::vec3(c) * k, c.a}; }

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
    if (lock.near && k != 1) f.items.push_back({kHalo[k], frame * basis, glm::vec4(glm::vec3(palette::kLock), 0.45f)});
    // Axle: from this ring out to the ring (or, for the outer, the stand) that holds it.
    const float inner_r = kRingRadius[k];
    const float outer_r = k == 0 ? kRingRadius[0] + 0.28f : kRingRadius[k - 1];
    for (float side : {1.0f, -1.0f}) {
      f.items.push_back(rod(frame, side * axis, inner_r - 0.01f, outer_r + 0.01f, 0.014f, color));
      f.items.push_back(ball(frame, side * axis * inner_r, 0.035f, color));
    }
    f.labels.push_back({glm::vec3(frame * glm::vec4(axis * (outer_r + 0.06f), 1.0f)),
                        std::string(1, axis_letter(o.axes[k])), color, 0.0f});
  }
  // The stand the outer axle turns in.
  const glm::vec3 a0 = axis_vector(o.axes[0]);
  for (float side : {1.0f, -1.0f})
    f.items.push_back(ball(glm::mat4(1.0f), side * a0 * (kRingRadius[0] + 0.28f), 0.05f,
                           dim(palette::axis(o.axes[0]), 0.8f)));
  if (lock.near) {
    // The direction no gimbal can turn about, shown as a yellow arrow both ways.
    add_arrow(f, glm::mat4(1.0f), lock.lost, 1.35f, 0.016f, palette::kLock);
    add_arrow(f, glm::mat4(1.0f), -lock.lost, 1.35f, 0.016f, palette::kLock);
    f.labels.push_back({lock.lost * 1.45f, "lost", palette::kLock, 0.0f});
  }
}

void add_body_axes(FrameData& f, const glm::mat3& orientation) {
  const glm::mat4 r(orientation);
  for (Axis a : {Axis::X, Axis::Y, Axis::Z}) {
    const glm::vec3 dir = axis_vector(a);
    add_arrow(f, r, dir, 0.95f, 0.018f, palette::axis(a));
    f.labels.push_back({glm::vec3(r * glm::vec4(dir * 1.03f, 1.0f)),
                        std::string(1, static_cast<char>(axis_letter(a) + ('a' - 'A'))),
                        palette::axis(a), 0.0f});
  }
}

void add_world(FrameData& f) {
  // World axes: thin lines through the origin, labelled at the positive end.
  for (Axis a : {Axis::X, Axis::Y, Axis::Z}) {
    const glm::vec3 d = axis_vector(a);
    const glm::vec4 c = dim(palette::axis(a), 0.85f);
    f.lines.push_back({-d * 1.7f, dim(c, 0.45f)});
    f.lines.push_back({glm::vec3(0.0f), dim(c, 0.45f)});
    f.lines.push_back({glm::vec3(0.0f), c});
    f.lines.push_back({d * 1.7f, c});
    f.labels.push_back({d * 1.78f, std::string("+") + axis_letter(a), c, 0.0f});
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
        {MeshId::Model, at * glm::mat4(g.r) * glm::scale(glm::mat4(1.0f), glm::vec3(1.1f)), color});
    if (!g.label.empty())
      f.labels.push_back({g.at + glm::vec3(0.0f, -0.72f, 0.0f), g.label, palette::kText, 0.0f});
  }
}

}  // namespace

void camera_matrices(const Camera& c, bool hud, int width, int height, glm::mat4& view,
                     glm::mat4& proj) {
  const double yaw = deg_to_rad(c.yaw_deg), pitch = deg_to_rad(c.pitch_deg);
  const glm::vec3 eye(static_cast<float>(c.distance * std::sin(yaw) * std::cos(pitch)),
                      static_cast<float>(c.distance * std::sin(pitch)),
                      static_cast<float>(c.distance * std::cos(yaw) * std::cos(pitch)));
  view = glm::lookAt(eye, glm::vec3(0.0f), glm::vec3(0, 1, 0));
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  proj = glm::perspective(glm::radians(38.0f), aspect, 0.05f, 50.0f);
  // With the HUD panel on the left of a landscape frame, centre the scene in the space to its right.
  if (hud && aspect > 1.2f)
    proj = glm::translate(glm::mat4(1.0f), glm::vec3(0.42f, 0.0f, 0.0f)) * proj;
}

namespace {

HudBlock caption_block(const DemoState& s, const FontFace& font, float em, int width) {
  const TextMetrics m = font.metrics(em * 1.1f);
  return hud_caption(s, m, caption_width(width, m));
}

void place_blocks(FrameData& f, const FontFace& font) {
  for (HudBlock& b : f.hud) place_block(b, font, f.width, f.height);
}

// One view of the state, showing the model `shown` (euler, quaternion or matrix). In a split view
// each half sits below its own, smaller HUD.
FrameData build_view(const DemoState& s, Mode shown, const FontFace& font, int width, int height) {
  const bool split = s.mode == Mode::Split;
  FrameData f;
  f.width = width;
  f.height = height;
  // Half-width views of a split: farther back, and lowered by about the HUD's height.
  Camera camera = s.camera;
  if (split) camera.distance *= kSplitDistance;
  camera_matrices(camera, s.hud, width, height, f.view, f.proj);
  if (split && s.hud)
    f.proj = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -kSplitLower, 0.0f)) * f.proj;
  add_world(f);
  // The aircraft: in Euler mode its orientation is the inner ring's frame.
  // Scaled from a largest extent of 1 to 1.1: a typical aircraft still clears the inner ring.
  const glm::mat3 orientation = s.orientation_in(shown);
  f.items.push_back({MeshId::Model,
                     glm::mat4(orientation) * glm::scale(glm::mat4(1.0f), glm::vec3(1.1f)),
                     glm::vec4(1.0f)});
  if (shown == Mode::Euler) add_rings(f, s);
  else add_body_axes(f, orientation);
  // Nothing here unless a scene or key asked for it.
  add_ghosts(f, s);
  const bool euler = shown == Mode::Euler;
  add_trail(f, euler ? s.trail_stack : s.trail_model,
            euler ? palette::kTrailStack : palette::kTrailModel, 0.016f);
  // Each half of a split view shows the other half's path too, thinner and dimmer.
  if (split)
    add_trail(f, euler ? s.trail_model : s.trail_stack,
              dim(euler ? palette::kTrailModel : palette::kTrailStack, 0.7f), 0.008f);
  const float em = hud_em_px(height, s.hud_scale * (split ? kSplitHudScale : 1.0f));
  for (Label& l : f.labels) l.size_px = em * 0.9f;
  if (s.hud) {
    f.hud.push_back(hud_main(s, shown, em));
    if (!s.caption.empty() && !split) f.hud.push_back(caption_block(s, font, em, width));
  }
  return f;
}


}  // namespace

FrameData build_frame(const DemoState& s, const FontFace& font, int width, int height) {
  FrameData f = build_view(s, s.mode, font, width, height);
  place_blocks(f, font);
  return f;
}

std::vector<FrameData> build_frames(const DemoState& s, const FontFace& font, int width,
                                    int height, const Overlay& overlay) {
  std::vector<FrameData> frames;
  const float em = hud_em_px(height, s.hud_scale);
  // Help and the viewer's status go over everything: into the single view, or into an overlay
  // across both halves of a split view.
  const auto add_overlay = [&](FrameData& f, bool split) {
    if (s.help) f.hud.push_back(hud_help(overlay.scenes, em * 0.75f));
    if (overlay.status.empty()) return;
    f.hud.push_back(hud_status(overlay.status, em * 0.6f));
    if (!split) return;
    // Top right belongs to the quaternion half's HUD: bottom left, above the caption.
    HudBlock& b = f.hud.back();
    b.anchor = Anchor::BottomLeft;
    for (const HudBlock& other : f.hud) {
      if (other.anchor != Anchor::BottomCentre || other.lines.empty()) continue;
      const TextMetrics m = font.metrics(other.size_px);
      b.offset.y = -(m.panel_height(other.lines.size()) + m.margin);
    }
  };
  if (s.mode != Mode::Split) {
    frames.push_back(build_view(s, s.mode, font, width, height));
    add_overlay(frames.back(), false);
    place_blocks(frames.back(), font);
    return frames;
  }
  // Split: a dark background shows as a two-pixel divider between the halves.
  FrameData back;
  back.width = width;
  back.height = height;
  back.clear = {0.04f, 0.04f, 0.05f, 1.0f};
  frames.push_back(back);
  const int left_w = std::max(1, width / 2 - 1);
  const int right_x = std::min(width - 1, width / 2 + 1);
  frames.push_back(build_view(s, Mode::Euler, font, left_w, height));
  frames.push_back(build_view(s, Mode::Quaternion, font, width - right_x, height));
  frames.back().x = right_x;
  FrameData over;
  over.width = width;
  over.height = height;
  over.clear_first = false;
  if (s.hud && !s.caption.empty()) over.hud.push_back(caption_block(s, font, em, width));
  add_overlay(over, true);
  frames.push_back(over);
  for (FrameData& f : frames) place_blocks(f, font);
  return frames;
}

}  // namespace gd
