// Grabbing the gimbal: picking rings from their drawn geometry, the ring drag, the arcball in
// quaternion and matrix modes (both frames) and in euler mode through the rate map, and the
// `drag` verb (app/state/drag.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "app/scenes/animation.h"
#include "app/scenes/script.h"
#include "app/screen/frame_builder.h"
#include "app/screen/grab_view.h"
#include "app/screen/scene_geometry.h"
#include "app/screen/stage.h"
#include "app/state/drag.h"
#include "core/angles.h"
#include "core/arcball.h"
#include "core/stack_follow.h"
#include "script_run.h"

namespace gd {
namespace {

double angle_between(const glm::dquat& a, const glm::dquat& b) {
  const glm::dquat d = glm::conjugate(a) * b;
  return rad_to_deg(2.0 * std::atan2(glm::length(glm::dvec3(d.x, d.y, d.z)), std::fabs(d.w)));
}

// A point of ring k's circle (as drawn: gimbal frame, ring normal, radius) facing the camera.
glm::dvec3 ring_point(const DemoState& s, int k, double angle_rad) {
  const glm::dmat3 frame(gimbal_frame(s.order, s.angles, static_cast<Gimbal>(k)));
  const glm::dvec3 n = glm::normalize(frame * glm::dvec3(ring_normal(s.order, k)));
  const glm::dvec3 e1 = glm::normalize(glm::cross(n, glm::dvec3(0.3, 0.5, 0.8)));
  const glm::dvec3 e2 = glm::cross(n, e1);
  return static_cast<double>(kRingRadius[k]) *
         (std::cos(angle_rad) * e1 + std::sin(angle_rad) * e2);
}

// The view point of a ring point nearer the camera than the origin, where no other ring lies in
// front of it (the first found).
bool ring_view_point(const DemoState& s, int k, glm::dvec2& at, glm::dvec3& world) {
  for (int i = 0; i < 72; ++i) {
    world = ring_point(s, k, 2.0 * kPi * i / 72.0);
    if (!view_point_of(s.camera, world, at)) continue;
    if (ring_at(s, at) == static_cast<Gimbal>(k)) return true;
  }
  return false;
}

TEST(Drag, EachRingIsPickedFromItsDrawnCircleAndNothingElsewhere) {
  DemoState s;
  s.angles = {30.0, 20.0, -15.0};
  for (int k = 0; k < 3; ++k) {
    glm::dvec2 at;
    glm::dvec3 world;
    ASSERT_TRUE(ring_view_point(s, k, at, world)) << k;
  }
  // The centre (the aircraft) and a corner are on no ring.
  EXPECT_FALSE(ring_at(s, {0.5, 0.5}));
  EXPECT_FALSE(ring_at(s, {0.02, 0.02}));
  // Quaternion mode has no rings to grab.
  s.mode = Mode::Quaternion;
  EXPECT_FALSE(ring_at(s, {0.5, 0.5}));
}

TEST(Drag, DraggingARingWithItsGrabbedPointTurnsThatGimbalAlone) {
  // A ring turns about its axle, which lies in its plane, so the grabbed point P moves by
  // u x P per radian. The turn is the cursor's move along that motion as seen on screen, g
  // (view units per radian), divided by |g|^2: moving the cursor by L along g turns L / |g|.
  // Grab points where the ring is seen well open (|g| at least half of the ring's radius as
  // seen), so that the edge-on floor does not apply.
  const double half = std::tan(std::asin(kStageRadius / kStageFramingDistance));
  int tried_all = 0;
  for (int k = 0; k < 3; ++k) {
    DemoState s;
    s.angles = {30.0, 20.0, -15.0};
    const double seen = kRingRadius[k] / (s.camera.distance * 2.0 * half);
    const glm::dvec3 u = gimbal_axes<double>(s.order, s.angles)[k];
    const glm::dvec3 eye = glm::normalize(glm::dvec3(glm::inverse(camera_view(s.camera, 1.0))[3]));
    int tried = 0, on_ring = 0;
    for (int i = 0; i < 72; ++i) {
      const glm::dvec3 p = ring_point(s, k, 2.0 * kPi * i / 72.0);
      glm::dvec2 at, ahead;
      // Points on the camera's side of the stage, so that the crossing picked is this one.
      if (glm::dot(p, eye) < 0.3 * kRingRadius[k]) continue;
      if (!view_point_of(s.camera, p, at) || ring_at(s, at) != static_cast<Gimbal>(k)) continue;
      // Where another stretch of the same ring passes near the ray through p, the ring is seen
      // nearly edge-on and the crossing grabbed need not be p's: not this test's case.
      const glm::dvec3 from = glm::dvec3(glm::inverse(camera_view(s.camera, s.camera.distance))[3]);
      const glm::dvec3 ray = glm::normalize(p - from);
      bool ambiguous = false;
      for (int m = 0; m < 360; ++m) {
        const glm::dvec3 q = ring_point(s, k, 2.0 * kPi * m / 360.0);
        if (glm::length(q - p) < 0.2) continue;
        ambiguous |= glm::length(q - from - glm::dot(q - from, ray) * ray) < 3.0 * kHaloTube;
      }
      if (ambiguous) continue;
      ASSERT_TRUE(view_point_of(s.camera, p + 1e-6 * glm::cross(u, p), ahead));
      const glm::dvec2 g = (ahead - at) / 1e-6;
      ++on_ring;
      if (glm::length(g) < 0.5 * seen) continue;
      const double want = 4.0;  // degrees
      const glm::dvec2 to = at + deg_to_rad(want) * g;
      DemoState t = s;
      begin_drag(t, at);
      ASSERT_TRUE(t.drag && t.drag->ring == static_cast<Gimbal>(k));
      EXPECT_EQ(t.hover, static_cast<Gimbal>(k));
      drag_to(t, to);
      end_drag(t);
      for (int j = 0; j < 3; ++j) {
        if (j == k) EXPECT_NEAR(t.angles[j] - s.angles[j], want, 1e-3) << k << " at " << i;
        else EXPECT_EQ(t.angles[j], s.angles[j]) << k << " " << j;
      }
      // A move across the tangent turns nothing.
      DemoState c = s;
      begin_drag(c, at);
      drag_to(c, at + 0.05 * glm::dvec2(-g.y, g.x) / glm::length(g));
      EXPECT_NEAR(c.angles[k], s.angles[k], 1e-6);
      EXPECT_FALSE(t.hover);
      ++tried;
    }
    std::printf("[ figures  ] ring %d: %d of %d points facing the camera tested\n", k, tried,
                on_ring);
    tried_all += tried;
  }
  // A ring seen face-on moves mostly towards the camera when it turns about its axle (in its
  // own plane), so few of its points qualify; the three together must give a good number.
  EXPECT_GT(tried_all, 8);
}

TEST(Drag, ArcballInQuaternionModeIsDqTimesQGlobalAndTheSameTurnLocal) {
  for (Frame f : {Frame::Global, Frame::Local}) {
    DemoState s = run(std::string("mode quaternion\nrotate x 40\nrotate y 25\nframe ") +
                      frame_name(f) + "\n");
    const glm::dquat q0(s.quat.q());
    const glm::dvec2 a{0.45, 0.55}, b{0.7, 0.3};
    const glm::dvec3 p0 = arcball_world_point(s.camera, a), p1 = arcball_world_point(s.camera, b);
    s = run("drag 0.45 0.55 0.7 0.3\n", s);
    const glm::dquat world = arcball_turn(p0, p1);
    // Global: q <- dq q. Local: q <- q dq with dq = q0^-1 world q0, the same turn under the hand.
    EXPECT_LT(angle_between(glm::dquat(s.quat.q()), world * q0), 1e-4) << frame_name(f);
    const glm::dquat dq = s.drag->dq;
    if (f == Frame::Global) EXPECT_LT(angle_between(dq, world), 1e-9);
    else EXPECT_LT(angle_between(q0 * dq, world * q0), 1e-9);
    // The grabbed point went to the point under the cursor.
    EXPECT_LT(glm::length(world * p0 - p1), 1e-9);
    // The matrix took the same turn.
    EXPECT_LT(angle_between(glm::quat_cast(glm::dmat3(s.matrix.r())), world * q0), 1e-3);
  }
}

TEST(Drag, ArcballInEulerModeAwayFromLockTheStackFollows) {
  DemoState s = run("euler 20 10 5\n");
  const glm::dquat q0 = euler_quat<double>(s.order, s.angles);
  const glm::dquat world = arcball_turn(arcball_world_point(s.camera, {0.5, 0.5}),
                                        arcball_world_point(s.camera, {0.62, 0.41}));
  s = run("drag 0.5 0.5 0.62 0.41\n", s);
  EXPECT_LT(angle_between(euler_quat<double>(s.order, s.angles), world * q0), 1e-3);
  EXPECT_LT(s.drag->refused_deg, 1e-3);
  EXPECT_TRUE(s.note.empty()) << s.note;
}

TEST(Drag, ArcballInEulerModeAtLockRefusesTheLostDirectionWithANote) {
  // YXZ at pitch 90, seen from the front: the lost direction is the view's own axis (z), so a
  // drag that would spin the aircraft about the line of sight cannot be done.
  DemoState s = run("view front\neuler 0 90 0\n");
  const LockInfo lock = lock_info(s.order, s.angles);
  ASSERT_TRUE(lock.locked);
  EXPECT_NEAR(std::fabs(lock.lost.z), 1.0, 1e-6);
  // From the rim's top right to its top left: an arc about the line of sight.
  s = run("drag 0.85 0.15 0.15 0.15\n", s);
  EXPECT_GT(s.drag->asked_deg, 10.0);
  EXPECT_GT(s.drag->refused_deg, 5.0);
  EXPECT_NE(s.note.find("lost direction"), std::string::npos) << s.note;
  EXPECT_NE(s.note.find("capped at 10x"), std::string::npos) << s.note;
}

TEST(Drag, TimedDragEndsWhereTheInstantOneDoes) {
  for (const char* start : {"euler 20 10 5\n", "mode quaternion\nframe local\nrotate x 30\n"}) {
    const DemoState now = run(std::string(start) + "drag 0.3 0.6 0.7 0.35\n");
    DemoState timed = run(std::string(start) + "drag 0.3 0.6 0.7 0.35 0.5\n");
    finish_animation(timed);
    EXPECT_LT(
        angle_between(glm::dquat(timed.orientation_quat()), glm::dquat(now.orientation_quat())),
        1e-6)
        << start;
    EXPECT_FALSE(timed.drag->active);
  }
}

TEST(Drag, BadDragLinesNameTheProblem) {
  EXPECT_NE(error_of("drag 0.5 0.5 0.6\n").find("'drag' takes 4 or 5 arguments"),
            std::string::npos);
  EXPECT_NE(error_of("drag 0.5 0.5 1.2 0.5\n").find("bad drag point '1.2'"), std::string::npos);
  EXPECT_NE(error_of("drag -0.1 0.5 0.2 0.5\n").find("bad drag point '-0.1'"), std::string::npos);
  EXPECT_NE(error_of("drag 0.5 0.5 0.6 0.5 0\n").find("bad duration '0'"), std::string::npos);
  EXPECT_NE(error_of("mode complex\ndrag 0.5 0.5 0.6 0.5\n").find("'drag'"), std::string::npos);
  EXPECT_NE(error_of("mode split\nfollow on\ndrag 0.5 0.5 0.6 0.5\n").find("follow is on"),
            std::string::npos);
}

TEST(Drag, InSplitViewTheStackHalfIsGrabbedAndTheQuaternionStays) {
  DemoState s = run("mode split\neuler 30 20 -15\n");
  ASSERT_EQ(s.mode, Mode::Split);
  const glm::dquat q0(s.quat.q());
  // A ring: that gimbal alone, shown in the stack half (drag mode euler).
  glm::dvec2 at;
  glm::dvec3 world;
  ASSERT_TRUE(ring_view_point(s, 1, at, world));
  DemoState t = s;
  begin_drag(t, at);
  ASSERT_TRUE(t.drag && t.drag->ring == Gimbal::Middle);
  EXPECT_EQ(t.drag->mode, Mode::Euler);
  // Along the grabbed point's motion on screen: a turn of the middle gimbal.
  drag_to(t, at + 0.03 * glm::normalize(t.drag->ring_velocity));
  end_drag(t);
  EXPECT_GT(std::fabs(t.angles[1] - s.angles[1]), 1.0);
  EXPECT_EQ(t.angles[0], s.angles[0]);
  EXPECT_EQ(t.angles[2], s.angles[2]);
  EXPECT_EQ(glm::dquat(t.quat.q()), q0);
  // Off the rings, the arcball asks the stack for the turn (as in euler mode); the quaternion
  // half stays as it was, to compare with.
  const glm::dquat turn = arcball_turn(arcball_world_point(s.camera, {0.5, 0.5}),
                                       arcball_world_point(s.camera, {0.6, 0.45}));
  const glm::dquat stack0 = euler_quat<double>(s.order, s.angles);
  t = run("drag 0.5 0.5 0.6 0.45\n", s);
  EXPECT_LT(angle_between(euler_quat<double>(t.order, t.angles), turn * stack0), 1e-3);
  EXPECT_EQ(glm::dquat(t.quat.q()), q0);
  // The stack half names its rings for --print-layout ("euler: ring outer"); the quaternion half
  // has none.
  const std::vector<FrameData> frames = build_frames(s, *hud_font(), 1280, 720);
  ASSERT_GE(frames.size(), 3u);
  int rings[2] = {0, 0};
  for (int h = 0; h < 2; ++h)
    for (const NamedRect& r : frames[1 + h].placed)
      rings[h] += r.name.find("ring ") != std::string::npos;
  EXPECT_EQ(rings[0], 3);
  EXPECT_EQ(rings[1], 0);
}

TEST(Drag, GrabViewMapsPixelsOfTheGrabbedViewOnly) {
  for (const Mode m : {Mode::Euler, Mode::Split}) {
    DemoState s;
    s.mode = m;
    GrabView g;
    const std::vector<FrameData> frames = build_frames(s, *hud_font(), 1280, 720);
    const FrameData& f = frames[m == Mode::Split ? 1 : 0];
    const glm::dvec2 want{0.3, 0.6};
    const glm::dvec2 pixel = pixel_at(f, want) + glm::dvec2(f.x, 0.0);
    const auto got = g.at(s, *hud_font(), {}, 1280, 720, pixel);
    ASSERT_TRUE(got) << mode_name(m);
    EXPECT_NEAR(got->x, want.x, 1e-9);
    EXPECT_NEAR(got->y, want.y, 1e-9);
    // Split view's quaternion half grabs nothing.
    EXPECT_EQ(g.at(s, *hud_font(), {}, 1280, 720, {1000.0, 360.0}).has_value(), m == Mode::Euler);
  }
  DemoState c;
  c.mode = Mode::Complex;
  GrabView g;
  EXPECT_FALSE(g.at(c, *hud_font(), {}, 1280, 720, {640.0, 360.0}));
}

TEST(Drag, LayoutNamesTheRingsInEulerMode) {
  DemoState s;
  s.angles = {30.0, 20.0, -15.0};
  const FrameData f = build_frame(s, *hud_font(), 1280, 720);
  int rings = 0;
  for (const NamedRect& r : f.placed)
    rings += r.name == "ring outer" || r.name == "ring middle" || r.name == "ring inner";
  EXPECT_EQ(rings, 3);
}

}  // namespace
}  // namespace gd
