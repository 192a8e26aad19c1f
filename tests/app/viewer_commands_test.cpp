// The commands added for the viewer: parsing, what they do in each mode, and animations that end
// exactly where the untimed command would.
#include <gtest/gtest.h>

#include "app/scenes/animation.h"
#include "app/scenes/script.h"
#include "app/state/motion.h"
#include "app/verbs/command.h"

namespace gd {
namespace {

Command parse(const std::string& line) {
  const ParsedLine r = parse_line(line);
  EXPECT_TRUE(r.error.empty()) << line << ": " << r.error;
  EXPECT_TRUE(r.command()) << line;
  return r.command() ? *r.command() : Command{};
}

std::string error_of(const std::string& line) { return parse_line(line).error; }

DemoState run(const std::string& text) {
  DemoState s;
  run_script(parse_script(text, "t.txt", Mode::Euler), s, nullptr);
  return s;
}

void expect_same(const glm::mat3& a, const glm::mat3& b, float tol = 0.0f) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(a[c][r], b[c][r], tol) << c << "," << r;
}

TEST(Nudge, EulerTurnsTheGimbalAboutThatAxis) {
  // YXZ: outer Y, middle X, inner Z.
  const DemoState s = run("nudge x 10\nnudge y 20\nnudge z -30\n");
  EXPECT_DOUBLE_EQ(s.angles[0], 20.0);
  EXPECT_DOUBLE_EQ(s.angles[1], 10.0);
  EXPECT_DOUBLE_EQ(s.angles[2], -30.0);
  EXPECT_TRUE(s.note.empty());
}

TEST(Nudge, ProperOrderTurnsTheInnerOccurrenceAndSaysWhenNoGimbalTurns) {
  EXPECT_EQ(gimbal_for_axis(*parse_order("XYX"), Axis::X), Gimbal::Inner);
  EXPECT_EQ(gimbal_for_axis(*parse_order("XYX"), Axis::Y), Gimbal::Middle);
  EXPECT_FALSE(gimbal_for_axis(*parse_order("XYX"), Axis::Z));
  const DemoState s = run("order XYX\nnudge x 10\nnudge z 5\n");
  EXPECT_DOUBLE_EQ(s.angles[2], 10.0);
  EXPECT_EQ(s.angles, EulerAngles(0.0, 0.0, 10.0));
  EXPECT_EQ(s.note, "order XYX has no Z gimbal: nothing turns about Z");
  // The next turning command clears the note.
  EXPECT_TRUE(run("order XYX\nnudge z 5\nnudge x 1\n").note.empty());
}

TEST(Nudge, QuaternionAndMatrixRotateInTheFrame) {
  for (const char* mode : {"quaternion", "matrix"}) {
    for (const char* frame : {"global", "local"}) {
      const std::string head = std::string("mode ") + mode + "\nframe " + frame + "\n";
      const DemoState n = run(head + "nudge y -90\nnudge x 90\nnudge y 90\n");
      const DemoState r = run(head + "rotate y -90\nrotate x 90\nrotate y 90\n");
      expect_same(n.orientation(), r.orientation());
    }
  }
}

TEST(Nudge, SplitDrivesBothTheStackAndTheQuaternion) {
  const DemoState s = run("mode split\nnudge y 40\nnudge x 30\n");
  EXPECT_EQ(s.angles, EulerAngles(40.0, 30.0, 0.0));  // gimbals: Y outer, X middle
  const DemoState q = run("mode quaternion\nrotate y 40\nrotate x 30\n");  // global frame
  EXPECT_EQ(s.quat.q(), q.quat.q());
  // The two differ: the middle gimbal turns about X as carried by the outer one (Ry Rx), the
  // quaternion about the world's X (Rx Ry).
  EXPECT_GT(
      glm::length(glm::vec3(euler_matrix(s.order, s.angles)[2] - glm::mat3_cast(s.quat.q())[2])),
      0.1f);
}

TEST(Mode, NextCyclesThroughSplitAndKeepsTheOrientation) {
  DemoState s;
  apply(s, parse("euler 30 40 50"));
  const glm::mat3 start = s.orientation();
  // Complex mode shows no 3D orientation; the one kept is the same when it comes back.
  const Mode cycle[] = {Mode::Quaternion, Mode::Matrix, Mode::Split, Mode::Complex, Mode::Euler};
  for (Mode want : cycle) {
    apply(s, parse("mode next"));
    EXPECT_EQ(s.mode, want);
    expect_same(s.orientation(), start, 2e-5f);
    expect_same(euler_matrix(s.order, s.display_angles()), start, 2e-5f);
  }
  apply(s, parse("mode previous"));
  EXPECT_EQ(s.mode, Mode::Complex);
  EXPECT_STREQ(mode_name(Mode::Split), "split");
}

TEST(Mode, SplitAllowsTurnAndRotateEachOnItsOwnSide) {
  const DemoState s = run("mode split\nturn middle 20\nrotate z 10\n");
  EXPECT_EQ(s.angles, EulerAngles(0.0, 20.0, 0.0));
  expect_same(glm::mat3_cast(s.quat.q()), axis_rotation(Axis::Z, 10.0), 1e-6f);
  EXPECT_NE(mode_problem(parse("rotate x 1"), Mode::Euler), "");
  EXPECT_EQ(mode_problem(parse("rotate x 1"), Mode::Split), "");
  EXPECT_EQ(mode_problem(parse("turn outer 1"), Mode::Split), "");
  EXPECT_NE(mode_problem(parse("animate 1 rotate x 1"), Mode::Euler), "");
  EXPECT_NE(mode_problem(parse("animate 1 turn outer 1"), Mode::Quaternion), "");
  EXPECT_EQ(mode_problem(parse("animate 1 nudge x 1"), Mode::Euler), "");
}

TEST(Order, NextAndPreviousCycleAllTwelve) {
  DemoState s;
  s.order = all_orders()[0];
  for (size_t i = 1; i <= 12; ++i) {
    apply(s, parse("order next"));
    EXPECT_EQ(s.order, all_orders()[i % 12]);
  }
  apply(s, parse("order previous"));
  EXPECT_EQ(s.order.name(), "ZYZ");  // both families: the last proper Euler order
}

TEST(Switches, ToggleAndNow) {
  DemoState s;
  apply(s, parse("frame toggle"));
  EXPECT_EQ(s.frame, Frame::Local);
  apply(s, parse("frame toggle"));
  EXPECT_EQ(s.frame, Frame::Global);
  apply(s, parse("renormalise toggle"));
  EXPECT_FALSE(s.quat.renormalise_enabled());
  apply(s, parse("help toggle"));
  EXPECT_TRUE(s.help);
  apply(s, parse("help off"));
  EXPECT_FALSE(s.help);
  // Switching re-orthonormalisation on by hand snaps a drifted matrix back at once.
  DemoState d = run("mode matrix\nexaggerate 8\nrepeat 2000 rotate y 1\nexaggerate off\n");
  ASSERT_GT(d.matrix.orthonormality_error(), 1e-2f);
  DemoState t = d;
  apply(t, parse("orthonormalise toggle"));
  EXPECT_TRUE(t.matrix.orthonormalise_enabled());
  EXPECT_LT(t.matrix.orthonormality_error(), 1e-5f);
  apply(d, parse("orthonormalise now"));
  EXPECT_FALSE(d.matrix.orthonormalise_enabled());
  EXPECT_LT(d.matrix.orthonormality_error(), 1e-5f);
  // The nose keeps its direction (Gram-Schmidt starts from the third column).
  DemoState q = run("mode quaternion\n");
  q.quat.set(glm::quat(2.0f, 0.0f, 0.0f, 0.0f));
  apply(q, parse("renormalise now"));
  EXPECT_FLOAT_EQ(q.quat.length(), 1.0f);
}

TEST(View, HudScaleOrbitAndZoomAreClamped) {
  DemoState s;
  for (int i = 0; i < 40; ++i) apply(s, parse("hud bigger"));
  EXPECT_FLOAT_EQ(s.hud_scale, kMaxHudScale);
  for (int i = 0; i < 40; ++i) apply(s, parse("hud smaller"));
  EXPECT_FLOAT_EQ(s.hud_scale, kMinHudScale);
  apply(s, parse("orbit 30 -10"));
  EXPECT_DOUBLE_EQ(s.camera.yaw_deg, 65.0);
  EXPECT_DOUBLE_EQ(s.camera.pitch_deg, 10.0);
  for (int i = 0; i < 20; ++i) apply(s, parse("orbit 0 10"));
  EXPECT_DOUBLE_EQ(s.camera.pitch_deg, 89.0);
  for (int i = 0; i < 60; ++i) apply(s, parse("zoom 0.5"));
  EXPECT_DOUBLE_EQ(s.camera.distance, kMinViewDistance);
  for (int i = 0; i < 60; ++i) apply(s, parse("zoom 2"));
  EXPECT_DOUBLE_EQ(s.camera.distance, kMaxViewDistance);
}

TEST(Extras, TrailGhostFollowDefaults) {
  DemoState s = run("mode split\ntrail on\nnudge y 10\nnudge y 10\n");
  EXPECT_EQ(s.trail_stack.size(), 3u);  // the first nudge records the start and the step
  EXPECT_EQ(s.trail_model.size(), 3u);
  EXPECT_NEAR(glm::length(s.trail_model.back()), kNoseTip, 1e-5f);
  apply(s, parse("trail clear"));
  EXPECT_TRUE(s.trail_stack.empty());
  EXPECT_TRUE(s.trail);
  apply(s, parse("nudge y 10"));
  EXPECT_EQ(s.trail_stack.size(), 1u);
  apply(s, parse("trail toggle"));
  EXPECT_FALSE(s.trail);
  EXPECT_TRUE(s.trail_stack.empty());
  apply(s, parse("ghost at 1 -2 2.5 left wing up # 2"));
  ASSERT_EQ(s.ghosts.size(), 1u);
  EXPECT_EQ(s.ghosts[0].label, "left wing up # 2");  // a label is taken verbatim
  EXPECT_EQ(s.ghosts[0].at, glm::vec3(1, -2, 2.5));
  apply(s, parse("ghost plain label"));
  EXPECT_EQ(s.ghosts[1].label, "plain label");
  EXPECT_EQ(s.ghosts[1].at, glm::vec3(0.0f));
  for (size_t i = s.ghosts.size(); i < kMaxGhosts; ++i) EXPECT_EQ(apply(s, parse("ghost")), "");
  // A ninth is an error, not a silent drop of the first.
  EXPECT_NE(apply(s, parse("ghost")).find("8 ghosts are shown already"), std::string::npos);
  EXPECT_EQ(s.ghosts.size(), kMaxGhosts);
  EXPECT_EQ(s.ghosts[0].label, "left wing up # 2");
  apply(s, parse("ghost clear"));
  EXPECT_TRUE(s.ghosts.empty());
  // Follow: the stack takes the quaternion's angles.
  DemoState f = run("euler 0 -80 0\nmode split\nfollow on\nframe local\nnudge y 10\n");
  expect_same(euler_matrix(f.order, f.angles), glm::mat3_cast(f.quat.q()), 1e-5f);
  EXPECT_GT(std::fabs(f.angles[0]), 40.0);  // the wild swing of the outer gimbal
  // Defaults: everything back, except the HUD size and visibility.
  DemoState d = run("hud bigger\nhud off\norder ZXZ\nmode matrix\nhelp on\ncaption x\ndefaults\n");
  EXPECT_FALSE(d.hud);
  EXPECT_FLOAT_EQ(d.hud_scale, kHudScaleStep);
  EXPECT_EQ(d.mode, Mode::Euler);
  EXPECT_EQ(d.order, default_order());
  EXPECT_FALSE(d.help);
  EXPECT_TRUE(d.caption.empty());
}

TEST(Animate, EndsExactlyWhereTheUntimedCommandDoes) {
  const std::pair<const char*, const char*> cases[] = {
      {"euler 10 20 30\nanimate 1.5 turn middle 77\n", "euler 10 20 30\nturn middle 77\n"},
      {"animate 0.5 nudge z -33\n", "nudge z -33\n"},
      {"mode matrix\nframe local\nrotate x 10\nanimate 2 rotate y -90\n",
       "mode matrix\nframe local\nrotate x 10\nrotate y -90\n"},
      {"mode quaternion\nanimate 2 nudge x 45\n", "mode quaternion\nnudge x 45\n"},
      {"mode matrix\nanimate 1 repeat 100001 rotate y 0.7\n",
       "mode matrix\nrepeat 100001 rotate y 0.7\n"},
      {"mode split\nanimate 1 nudge y 50\n", "mode split\nnudge y 50\n"},
  };
  for (const auto& [timed, untimed] : cases) {
    const DemoState a = run(timed), b = run(untimed);
    EXPECT_FALSE(a.animation) << timed;
    EXPECT_EQ(a.angles, b.angles) << timed;
    EXPECT_EQ(a.quat.q(), b.quat.q()) << timed;
    EXPECT_EQ(a.matrix.r(), b.matrix.r()) << timed;
  }
}

TEST(Animate, TicksAndAKeyFinishesIt) {
  DemoState s;
  apply(s, parse("animate 1 turn outer 60"));
  ASSERT_TRUE(s.animation);
  EXPECT_EQ(s.animation->ticks, kTicksPerSecond);
  for (int i = 0; i < 30; ++i) advance_animation(s);
  EXPECT_DOUBLE_EQ(s.angles[0], 30.0);
  // A turning key during the animation: the animation jumps to its end first.
  apply(s, parse("nudge x 5"));
  EXPECT_FALSE(s.animation);
  EXPECT_EQ(s.angles, EulerAngles(60.0, 5.0, 0.0));
  // A camera move does not.
  apply(s, parse("animate 1 turn outer 10"));
  apply(s, parse("orbit 5 0"));
  EXPECT_TRUE(s.animation);
  EXPECT_EQ(ticks_for(0.001), 1);
  EXPECT_EQ(ticks_for(2.5), 150);
}

TEST(Interpolate, LerpsTheAnglesAndSlerpsTheQuaternion) {
  DemoState s;
  apply(s, parse("mode split"));
  apply(s, parse("interpolate 1 160 50 160"));
  for (int i = 0; i < 30; ++i) advance_animation(s);
  EXPECT_NEAR(s.angles[0], 80.0, 1e-9);  // halfway, angle by angle
  EXPECT_NEAR(s.angles[1], 25.0, 1e-9);
  EXPECT_NEAR(s.quat.length(), 1.0f, 1e-6f);
  const glm::quat end = euler_quat(s.order, EulerAngles(160.0, 50.0, 160.0));
  EXPECT_NEAR(std::fabs(glm::dot(s.quat.q(), glm::slerp(glm::quat(1, 0, 0, 0), end, 0.5f))), 1.0f,
              1e-6f);
  for (int i = 0; i < 30; ++i) advance_animation(s);
  EXPECT_FALSE(s.animation);
  EXPECT_EQ(s.quat.q(), end);
  EXPECT_EQ(s.angles, EulerAngles(160.0, 50.0, 160.0));
}

TEST(Parse, NewCommandsAndTheirErrors) {
  EXPECT_EQ(parse("mode split").mode, Mode::Split);
  EXPECT_EQ(parse("mode next").step, 1);
  EXPECT_EQ(parse("order previous").step, -1);
  EXPECT_EQ(parse("hud bigger").step, 1);
  EXPECT_EQ(parse_line("wait 2").action()->kind, DriverAction::Kind::Wait);
  EXPECT_DOUBLE_EQ(parse_line("wait 2").action()->seconds, 2.0);
  EXPECT_EQ(parse_line("step").action()->kind, DriverAction::Kind::Step);
  EXPECT_EQ(parse_line("screenshot a.png").action()->path, "a.png");
  const Command a = parse("animate 2.5 repeat 1000 rotate y 0.05");
  EXPECT_STREQ(a.name(), "animate");
  ASSERT_TRUE(a.inner);
  EXPECT_STREQ(a.inner->name(), "rotate");
  EXPECT_EQ(a.inner->count, 1000u);
  EXPECT_DOUBLE_EQ(a.seconds, 2.5);
  EXPECT_NE(error_of("nudge w 3").find("bad axis 'w'"), std::string::npos);
  EXPECT_NE(error_of("nudge x").find("'nudge' takes 2 arguments"), std::string::npos);
  EXPECT_NE(error_of("mode sideways").find("or split, complex, next, previous"), std::string::npos);
  EXPECT_NE(error_of("order next2").find("(or next, previous)"), std::string::npos);
  EXPECT_NE(error_of("frame upside").find("(or toggle)"), std::string::npos);
  EXPECT_NE(error_of("hud huge").find("(or bigger, smaller, compact, full, detail)"),
            std::string::npos);
  EXPECT_NE(error_of("renormalise later").find("(or toggle, now)"), std::string::npos);
  EXPECT_NE(error_of("trail maybe").find("expected on|off|toggle|clear"), std::string::npos);
  EXPECT_NE(error_of("wait 0").find("bad duration '0' for 'wait'"), std::string::npos);
  EXPECT_NE(error_of("wait 601").find("bad duration"), std::string::npos);
  EXPECT_NE(
      error_of("animate 2 euler 1 2 3").find("spreads only turn, nudge, rotate, repeat and cturn"),
      std::string::npos);
  EXPECT_NE(error_of("animate 2 turn sideways 3").find("bad gimbal 'sideways'"), std::string::npos);
  EXPECT_NE(error_of("animate x turn outer 3").find("bad duration 'x' for 'animate'"),
            std::string::npos);
  EXPECT_NE(error_of("interpolate 2 1 2").find("'interpolate' takes 4 arguments"),
            std::string::npos);
  EXPECT_NE(error_of("zoom 0").find("bad zoom"), std::string::npos);
  EXPECT_NE(error_of("orbit 1").find("'orbit' takes 2 arguments"), std::string::npos);
  EXPECT_NE(error_of("ghost at 1 2").find("'ghost at' needs a place"), std::string::npos);
  EXPECT_NE(error_of("ghost at 1 2 99").find("bad ghost place '99'"), std::string::npos);
  EXPECT_NE(error_of("ghost at 3 0 0").find("outside the view"), std::string::npos);
  // Captions: verbatim to the end of the line, '#' included; every character drawable.
  EXPECT_EQ(parse("caption Step #1 of 3").text, "Step #1 of 3");
  EXPECT_EQ(parse("caption \xce\xb8 = 90\xc2\xb0 \xe2\x80\x94 q\xe2\x81\xbb\xc2\xb9 v\xe2\x80\xb2 "
                  "\xc2\xb7 a")
                .text,
            "\xce\xb8 = 90\xc2\xb0 \xe2\x80\x94 q\xe2\x81\xbb\xc2\xb9 v\xe2\x80\xb2 \xc2\xb7 a");
  EXPECT_EQ(error_of("caption smile \xe2\x98\xba"),
            "caption: U+263A '\xe2\x98\xba' is not in the HUD font");
  EXPECT_EQ(error_of("caption a\tb"), "caption: U+0009 '\\x09' is not in the HUD font");
  EXPECT_NE(error_of("defaults now").find("'defaults' takes 0 arguments"), std::string::npos);
  EXPECT_NE(error_of("step 2").find("'step' takes 0 arguments"), std::string::npos);
  // Scripts track the mode through next/previous and defaults.
  EXPECT_NO_THROW(parse_script("mode next\nrotate x 1\nmode next\nmode next\nturn outer 1\n", "t",
                               Mode::Euler));
  EXPECT_THROW(parse_script("mode quaternion\ndefaults\nrotate x 1\n", "t", Mode::Euler),
               ScriptError);
}

}  // namespace
}  // namespace gd
