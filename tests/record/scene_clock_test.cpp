// Scene time for recordings (record/scene_clock.h), with no GL: which tick each output frame
// shows, holds for steps and the final state, and the frame counts of the bundled scenes.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "app/scenes/lecture_scenes.h"
#include "record/scene_clock.h"

namespace gd {
namespace {

Script script(const std::string& text) { return parse_script(text, "s.txt", Mode::Euler); }

struct Frame {
  long long tick;
  bool changed;
  double outer;  // the outer gimbal's angle, degrees
  std::string caption;
};

std::vector<Frame> play(const std::string& text, RecordTiming t,
                        std::vector<long long>* shots = nullptr) {
  Player player(script(text));
  DemoState s;
  long long frame = -1;
  SceneClock clock(player, s, t, [&](const DemoState&, const std::string&) {
    if (shots) shots->push_back(frame + 1);  // next() is moving to frame + 1
  });
  std::vector<Frame> out;
  while (clock.next()) {
    frame = clock.frame();
    EXPECT_EQ(clock.frame(), static_cast<long long>(out.size()));
    out.push_back({clock.tick(), clock.changed(), s.angles[0], s.caption});
  }
  return out;
}

RecordTiming at(int fps, double step_hold = 1.5) {
  RecordTiming t;
  t.fps = fps;
  t.step_hold_seconds = step_hold;
  return t;
}

TEST(SceneClock, AnEmptyScriptIsTheFinalHoldAlone) {
  const std::vector<Frame> f = play("", at(30));
  ASSERT_EQ(f.size(), 60u);  // 2 s at 30 fps
  EXPECT_TRUE(f[0].changed);
  for (size_t k = 1; k < f.size(); ++k) EXPECT_FALSE(f[k].changed) << k;
}

TEST(SceneClock, AnAnimationTakesItsTimeAndEachFrameShowsItsTick) {
  // 60 degrees over 1 s: one degree a tick; at 30 fps frame k shows tick 2k.
  const std::vector<Frame> f = play("animate 1 turn outer 60\n", at(30));
  ASSERT_EQ(f.size(), 90u);  // 1 s + 2 s
  for (size_t k = 0; k < f.size(); ++k) {
    EXPECT_EQ(f[k].tick, static_cast<long long>(2 * k));
    EXPECT_NEAR(f[k].outer, std::min(60.0, 2.0 * k), 1e-9) << k;
    EXPECT_EQ(f[k].changed, k <= 30) << k;  // the last tick of the animation is frame 30
  }
}

TEST(SceneClock, WaitsTakeTheirTimeAndChangeNothing) {
  const std::vector<Frame> f = play("caption a\nwait 0.5\ncaption b\n", at(30));
  ASSERT_EQ(f.size(), 75u);  // 0.5 s + 2 s
  EXPECT_EQ(f[14].caption, "a");
  EXPECT_EQ(f[15].caption, "b");  // tick 30
  for (size_t k = 1; k < f.size(); ++k) EXPECT_EQ(f[k].changed, k == 15) << k;
}

TEST(SceneClock, AStepHoldsForStepHoldSeconds) {
  const std::vector<Frame> f = play("caption a\nstep\ncaption b\nstep\ncaption c\n", at(30, 1.5));
  ASSERT_EQ(f.size(), 150u);  // 1.5 + 1.5 + 2 s
  EXPECT_EQ(f[44].caption, "a");
  EXPECT_EQ(f[45].caption, "b");  // tick 90
  EXPECT_EQ(f[90].caption, "c");  // tick 180
  EXPECT_EQ(f[89].caption, "b");
}

TEST(SceneClock, StepHoldZeroLetsStepsPass) {
  const std::vector<Frame> f = play("caption a\nstep\ncaption b\nstep\n", at(30, 0.0));
  ASSERT_EQ(f.size(), 60u);
  EXPECT_EQ(f[0].caption, "b");
}

TEST(SceneClock, TwentyFourFramesASecondSampleTheTicks) {
  const std::vector<Frame> f = play("wait 1\n", at(24));
  ASSERT_EQ(f.size(), 72u);  // 3 s at 24 fps
  const long long want[] = {0, 2, 5, 7, 10, 12, 15};
  for (size_t k = 0; k < 7; ++k) EXPECT_EQ(f[k].tick, want[k]);
}

TEST(SceneClock, AboveSixtyFramesASecondTicksRepeat) {
  const std::vector<Frame> f = play("animate 0.5 turn outer 30\n", at(240));
  ASSERT_EQ(f.size(), 600u);  // 2.5 s at 240 fps
  EXPECT_EQ(f[4].tick, 1);
  EXPECT_EQ(f[7].tick, 1);
  EXPECT_TRUE(f[4].changed);
  EXPECT_FALSE(f[5].changed);  // the same tick again
}

TEST(SceneClock, ALengthThatIsNotAWholeNumberOfFramesRoundsUp) {
  // 1/60 s + 2 s = 121 ticks: 60.5 frames' time at 30 fps, so 61 frames (within one frame).
  EXPECT_EQ(play("animate 0.0166 turn outer 1\n", at(30)).size(), 61u);
}

TEST(SceneClock, ScreenshotLinesComeOnceAtTheirTime) {
  std::vector<long long> shots;
  play("wait 1\nscreenshot a.png\nwait 1\nstep\nscreenshot b.png\n", at(30, 1.0), &shots);
  ASSERT_EQ(shots.size(), 2u);
  EXPECT_EQ(shots[0], 30);
  EXPECT_EQ(shots[1], 90);
}

TEST(SceneClock, CountFramesPlaysAgainstACopy) {
  const Script s = script("animate 1 turn outer 60\nstep\n");
  DemoState start;
  EXPECT_EQ(count_frames(s, start, at(30, 1.0)), 120);  // 1 + 1 + 2 s
  EXPECT_EQ(start.angles[0], 0.0);
}

// The length of a bundled scene from its lines alone: waits, animations and interpolations take
// their seconds, steps the hold, then 2 s. The clock must agree to the frame.
double scene_seconds(const Script& s, double step_hold) {
  double t = 2.0;
  for (const ScriptLine& l : s.lines) {
    if (const DriverAction* a = l.action()) {
      if (a->kind == DriverAction::Kind::Wait) t += a->seconds;
      if (a->kind == DriverAction::Kind::Step) t += step_hold;
    } else {
      t += l.command()->seconds;  // animate and interpolate take their seconds, the rest none
    }
  }
  return t;
}

TEST(SceneClock, BundledScenesLastTheirScriptedTime) {
  const std::vector<SceneFile> scenes = list_scenes(GIMBAL_SCENES_DIR);
  ASSERT_FALSE(scenes.empty());
  for (const SceneFile& f : scenes) {
    const Script s = load_script(f.path, Mode::Euler);
    for (const RecordTiming t : {at(30, 1.5), at(24, 1.0), at(60, 0.0)}) {
      const double seconds = scene_seconds(s, t.step_hold_seconds);
      const long long frames = count_frames(s, DemoState{}, t);
      EXPECT_EQ(frames, static_cast<long long>(std::ceil(seconds * t.fps - 1e-9)))
          << f.path << " at " << t.fps << " fps";
    }
  }
}

}  // namespace
}  // namespace gd
