// Script playback over time (waits, steps, animations) and the viewer's session driven by key
// commands, with no window.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "app/screen/frame_builder.h"
#include "app/session/session.h"
#include "app/verbs/keymap.h"

namespace gd {
namespace {

Script script(const std::string& text) { return parse_script(text, "s.txt", Mode::Euler); }

Input key(Key k, bool shift = false) {
  Mods m;
  m.shift = shift;
  return *map_key(k, m, k == Key::Escape ? KeyEvent::Release : KeyEvent::Press);
}

TEST(Player, WaitsStepsAndAnimationsTakeTheirTime) {
  Player p(script("caption one\nwait 0.5\nanimate 1 turn outer 60\nstep\ncaption two\n"));
  DemoState s;
  EXPECT_EQ(p.steps_total(), 1);
  p.run(s, 0, nullptr);
  EXPECT_EQ(s.caption, "one");
  EXPECT_TRUE(p.needs_time(s));  // in the wait
  p.run(s, 30, nullptr);         // the wait is 30 ticks
  EXPECT_TRUE(s.animation);      // the animation has started, no tick of it yet
  p.run(s, 30, nullptr);
  EXPECT_DOUBLE_EQ(s.angles[0], 30.0);
  p.run(s, 1000, nullptr);
  EXPECT_DOUBLE_EQ(s.angles[0], 60.0);
  EXPECT_TRUE(p.paused_at_step());
  EXPECT_FALSE(p.needs_time(s));
  EXPECT_EQ(p.steps_done(), 1);
  p.run(s, 1000, nullptr);
  EXPECT_EQ(s.caption, "one");  // still waiting for the step key
  p.skip(s);
  p.run(s, 0, nullptr);
  EXPECT_EQ(s.caption, "two");
  EXPECT_TRUE(p.finished(s));
}

TEST(Player, SkipEndsAWaitOrAnAnimation) {
  Player p(script("animate 10 turn inner 90\nwait 100\ncaption done\n"));
  DemoState s;
  p.run(s, 1, nullptr);
  p.skip(s);  // the animation jumps to its end
  EXPECT_DOUBLE_EQ(s.angles[2], 90.0);
  p.run(s, 1, nullptr);
  EXPECT_TRUE(p.needs_time(s));
  p.skip(s);  // and the wait ends
  p.run(s, 0, nullptr);
  EXPECT_EQ(s.caption, "done");
}

TEST(Player, RunScriptGivesThePlayedEndState) {
  const std::string text =
      "mode split\ntrail on\ninterpolate 2 100 40 -60\nstep\nanimate 1 nudge y 30\nwait 3\n";
  DemoState a, b;
  run_script(script(text), a, nullptr);
  Player p(script(text));
  for (int i = 0; i < 1000 && !p.finished(b); ++i) {
    p.run(b, 7, nullptr);  // any slicing of time gives the same state
    if (p.paused_at_step()) p.skip(b);
  }
  EXPECT_EQ(a.angles, b.angles);
  EXPECT_EQ(a.quat.q(), b.quat.q());
  EXPECT_EQ(a.trail_stack.size(), b.trail_stack.size());
}

TEST(Session, AKeyMidSceneTakesItToItsNextStepFirst) {
  // Keys during a scene cannot make its later lines fail: the scene goes to its next step (here
  // its end), then the key acts.
  Session session;
  session.play(script("mode quaternion\nwait 1\nrotate x 10\n"));
  session.advance(0, nullptr);
  const Session::Result k = session.handle(key(Key::M, true));  // back to matrix, mid-script
  EXPECT_TRUE(k.message.empty()) << k.message;
  EXPECT_EQ(session.state().mode, Mode::Euler);  // quaternion -> (previous) euler
  const Session::Result r = session.advance(100, nullptr);
  EXPECT_TRUE(r.message.empty()) << r.message;
  EXPECT_NEAR(session.state().quat.q().x, std::sin(glm::radians(5.0f)), 1e-6f);
  EXPECT_EQ(session.status(), "script s.txt | end");
}

TEST(Session, AKeysModeChangeLeavesTheCaptionWithItsMode) {
  // Scene 1's lock caption speaks of the gimbal's axles: M to the quaternion hides it, and it is
  // back with the gimbal. A script's own mode line carries its caption along.
  Session session;
  session.play(
      script("euler 0 90 0\ncaption LOCKED: the axles are parallel\nstep\n"
             "mode quaternion\n"));
  session.advance(0, nullptr);
  ASSERT_TRUE(caption_shown(session.state()));
  session.handle(key(Key::M));
  EXPECT_EQ(session.state().mode, Mode::Quaternion);
  EXPECT_FALSE(caption_shown(session.state()));
  const auto has_caption = [](const DemoState& s) {
    const FrameData f = build_frame(s, *hud_font(), 1024, 768);
    return std::any_of(f.panels.begin(), f.panels.end(),
                       [](const NamedRect& p) { return p.name == "caption"; });
  };
  EXPECT_FALSE(has_caption(session.state()));
  session.handle(key(Key::M, true));
  EXPECT_EQ(session.state().mode, Mode::Euler);
  EXPECT_TRUE(caption_shown(session.state()));
  EXPECT_TRUE(has_caption(session.state()));
  EXPECT_FALSE(session.state().caption_earlier);  // back as written: M moved nothing
  // Keys that do not change the mode leave it shown; the script's next step (its mode line)
  // takes the caption into quaternion mode.
  session.handle(key(Key::Plus));
  EXPECT_TRUE(caption_shown(session.state()));
  session.handle(key(Key::M));
  session.handle(key(Key::PageDown));
  session.advance(100, nullptr);
  EXPECT_EQ(session.state().mode, Mode::Quaternion);
  EXPECT_TRUE(caption_shown(session.state()));
  // Lines typed on their own (the web page's command box) are script lines: after M, a caption
  // line shows in the mode it is typed in, and a mode line takes it along.
  Session typed;
  typed.handle(key(Key::M));
  typed.run_line(*parse_script("caption typed in quaternion mode", "box", Mode::Quaternion)
                      .lines.front()
                      .command());
  EXPECT_TRUE(caption_shown(typed.state()));
  typed.run_line(*parse_script("mode matrix", "box", Mode::Quaternion).lines.front().command());
  EXPECT_TRUE(caption_shown(typed.state()));
  EXPECT_FALSE(typed.state().caption_earlier);
}

TEST(Session, AKeyThatMovesTheStateMarksTheCaptionEarlier) {
  // Scene 1's lock step: a pitch key leaves the gimbal near lock, no longer locked, so the caption
  // reads "Earlier: LOCKED: ...". A grab without a move, the HUD size or a plot change nothing;
  // the step itself, reached again, shows the caption as written.
  Session session;
  session.play(
      script("euler 0 10 0\ncaption Pitch 10\nstep\neuler 0 90 0\n"
             "caption LOCKED: the axles are parallel\nstep\nturn inner 5\n"));
  session.advance(0, nullptr);
  session.handle(key(Key::PageDown));
  session.advance(100, nullptr);
  ASSERT_EQ(session.status(), "script s.txt | step 2/2: Space for the next");
  const auto caption = [](const DemoState& s) {
    const FrameData f = build_frame(s, *hud_font(), 1024, 768);
    std::string text;
    for (const HudBlock& b : f.hud)
      if (b.layout_name == "caption")
        for (const HudLine& l : b.lines) text += (text.empty() ? "" : " ") + l.text;
    return text;
  };
  EXPECT_EQ(caption(session.state()), "LOCKED: the axles are parallel");
  session.handle(grab_command(GrabStep::Press, {0.5, 0.5}));
  session.handle(grab_command(GrabStep::Release, {0.5, 0.5}));
  session.handle(key(Key::Plus));
  session.handle(key(Key::K));
  EXPECT_FALSE(session.state().caption_earlier);
  session.handle(key(Key::W));
  EXPECT_TRUE(session.state().caption_earlier);
  EXPECT_EQ(caption(session.state()), "Earlier: LOCKED: the axles are parallel");
  session.handle(key(Key::W));  // once, however many keys
  EXPECT_EQ(caption(session.state()), "Earlier: LOCKED: the axles are parallel");
  session.handle(key(Key::PageUp));
  EXPECT_EQ(caption(session.state()), "Pitch 10");
  session.handle(key(Key::PageDown));
  session.advance(100, nullptr);
  EXPECT_EQ(caption(session.state()), "LOCKED: the axles are parallel");
}

TEST(Session, AnOrbitFromTheViewACaptionWasWrittenForMarksItEarlier) {
  // Scene 10's step 2 says "from the front" and sets the front view (after its first caption,
  // before its second): turned round more than 10 degrees by the mouse, it reads "Earlier: ...".
  // Steps 1 and 3 set no view: their captions hold from any side. The step reached again shows
  // its caption as written.
  Session session;
  session.play(
      script("caption Pitch 20\neuler 0 20 0\nstep\ncaption Locked, from the front\n"
             "view front\neuler 0 90 0\ncaption About the line of sight\nstep\n"
             "caption Quaternion\nmode quaternion\nstep\n"));
  session.advance(0, nullptr);
  session.handle(drag_command(-200.0, 0.0));  // far round
  EXPECT_FALSE(session.state().caption_earlier);
  session.handle(key(Key::PageDown));
  session.advance(100, nullptr);
  ASSERT_EQ(session.state().caption, "About the line of sight");
  ASSERT_TRUE(session.state().caption_view);
  // A few degrees (a nudge of the mouse) still reads as from the front.
  const double per_pixel = std::abs(drag_command(1.0, 0.0).vec.x);
  session.handle(drag_command(5.0 / per_pixel, 0.0));
  EXPECT_FALSE(session.state().caption_earlier);
  session.handle(drag_command(10.0 / per_pixel, 0.0));  // 15 degrees round in all
  EXPECT_TRUE(session.state().caption_earlier);
  EXPECT_NEAR(view_angle_deg(session.state().camera, *session.state().caption_view), 15.0, 1e-9);
  session.handle(key(Key::PageUp));
  session.handle(key(Key::PageDown));
  session.advance(100, nullptr);
  EXPECT_FALSE(session.state().caption_earlier);
  session.handle(key(Key::PageDown));
  session.advance(100, nullptr);
  ASSERT_EQ(session.state().caption, "Quaternion");
  EXPECT_FALSE(session.state().caption_view);
  session.handle(drag_command(-200.0, 0.0));
  EXPECT_FALSE(session.state().caption_earlier);
}

TEST(Session, AHoverRedrawsOnlyWhenTheLitRingChanges) {
  // Every mouse move is a hover: the same ring (or none) again changes nothing to draw.
  Session session;
  const glm::dvec2 on_outer{0.5, 0.8}, off{0.02, 0.02};
  Session::Result r = session.handle(hover_command(on_outer));
  ASSERT_EQ(session.state().hover, Gimbal::Outer);
  EXPECT_TRUE(r.changed);
  EXPECT_FALSE(session.handle(hover_command(on_outer + glm::dvec2(0.0, 0.002))).changed);
  r = session.handle(hover_command(off));
  EXPECT_FALSE(session.state().hover);
  EXPECT_TRUE(r.changed);
  EXPECT_FALSE(session.handle(hover_command(off + glm::dvec2(0.01, 0.0))).changed);
}

TEST(Session, StepsAreAbsoluteForwardsAndBack) {
  const char* text =
      "caption one\neuler 10 0 0\nstep\ncaption two\nanimate 1 turn middle 80\nstep\n"
      "caption three\nturn inner 30\n";
  Session session;
  session.play(script(text));
  session.advance(0, nullptr);
  ASSERT_EQ(session.status(), "script s.txt | step 1/2: Space for the next");
  const DemoState step1 = session.state();
  // Stray keys at step 1, then on to step 2: the same state as without them.
  for (Key k : {Key::W, Key::W, Key::W, Key::O, Key::Plus}) session.handle(key(k));
  session.handle(key(Key::PageDown));
  session.advance(1000, nullptr);
  ASSERT_EQ(session.status(), "script s.txt | step 2/2: Space for the next");
  EXPECT_EQ(session.state().angles, EulerAngles(10.0, 80.0, 0.0));
  EXPECT_EQ(session.state().order, default_order());
  EXPECT_EQ(session.state().caption, "two");
  const DemoState step2 = session.state();
  // PgUp: exactly step 1's state, keys or not.
  session.handle(key(Key::S));
  session.handle(key(Key::PageUp));
  EXPECT_EQ(session.state().angles, step1.angles);
  EXPECT_EQ(session.state().caption, step1.caption);
  EXPECT_EQ(session.status(), "script s.txt | step 1/2: Space for the next");
  // Space while the animation plays skips it; at step 2 again the same state.
  session.handle(key(Key::Space));
  session.advance(10, nullptr);
  session.handle(key(Key::Space));
  session.advance(0, nullptr);
  EXPECT_EQ(session.state().angles, step2.angles);
  // A key while the scene plays takes it to its next step first.
  session.handle(key(Key::Space));
  session.handle(key(Key::W));
  EXPECT_EQ(session.state().caption, "three");
  // PgUp from the end: the last step.
  session.handle(key(Key::PageUp));
  EXPECT_EQ(session.state().angles, step2.angles);
}

TEST(Session, AnEditedScriptReloadsAtItsStep) {
  Session session;
  session.play(script("caption a\nstep\ncaption b\nstep\ncaption c\n"));
  session.advance(0, nullptr);
  session.handle(key(Key::Space));
  session.advance(0, nullptr);
  ASSERT_EQ(session.state().caption, "b");
  EXPECT_TRUE(session.reload(script("caption a\nstep\ncaption B edited\nstep\ncaption c\n")));
  EXPECT_EQ(session.state().caption, "B edited");
  EXPECT_EQ(session.status(), "script s.txt | step 2/2: Space for the next");
}

TEST(Session, TogglesSayWhatChangedAndWhereItApplies) {
  Session session;
  EXPECT_EQ(session.handle(key(Key::G)).note, "frame: local - used by quaternion and matrix modes");
  EXPECT_EQ(session.handle(key(Key::N)).note, "renormalise: off - used by quaternion mode");
  EXPECT_EQ(session.handle(key(Key::U)).note, "re-orthonormalise: on - used by matrix mode");
  EXPECT_EQ(session.handle(key(Key::F)).note, "follow: on - used by split view");
  session.handle(key(Key::M));
  EXPECT_EQ(session.handle(key(Key::G)).note, "frame: global");
  EXPECT_EQ(session.handle(key(Key::V)).note, "HUD: compact");
  EXPECT_TRUE(session.handle(key(Key::B)).changed);
  EXPECT_TRUE(session.state().blank);
}

// A presenter's blank: while black, any key only brings the picture back. PgDn then does not
// move on (the audience has not seen the step), H shows no help, W turns nothing; B toggles.
TEST(Session, WhileBlankedAnyKeyOnlyUnblanks) {
  Session session;
  session.play(script("caption one\nstep\ncaption two\nstep\n"));
  session.advance(0, nullptr);
  ASSERT_EQ(session.status(), "script s.txt | step 1/2: Space for the next");
  const DemoState before = session.state();
  for (Key k :
       {Key::PageDown, Key::Space, Key::H, Key::W, Key::M, Key::B, Key::Period, Key::Escape}) {
    ASSERT_TRUE(session.handle(key(Key::B)).changed);
    ASSERT_TRUE(session.state().blank);
    const Session::Result r = session.handle(key(k));
    EXPECT_TRUE(r.changed);
    EXPECT_FALSE(r.quit);
    EXPECT_TRUE(r.screenshot.empty());
    EXPECT_FALSE(session.state().blank) << static_cast<int>(k);
    session.advance(1000, nullptr);
    EXPECT_EQ(session.status(), "script s.txt | step 1/2: Space for the next");
    EXPECT_EQ(session.state().caption, before.caption);
    EXPECT_EQ(session.state().angles, before.angles);
    EXPECT_EQ(session.state().mode, before.mode);
    EXPECT_EQ(session.state().help, before.help);
  }
  // Not blanked, PgDn goes on as before.
  session.handle(key(Key::PageDown));
  session.advance(1000, nullptr);
  EXPECT_EQ(session.status(), "script s.txt | step 2/2: Space for the next");
}

class SessionScenes : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("gimbal-session-" + std::to_string(::getpid()) + "-" +
            std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    std::filesystem::create_directories(dir_);
    write("02-second.txt", "# Second scene\ncaption second\nstep\ncaption second, later\n");
    write("01-first.txt", "# First scene\nmode matrix\ncaption first\nanimate 1 rotate y 90\n");
    write("notes.md", "not a scene\n");
    write("03-broken.txt", "# Broken\ntwirl\n");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  std::filesystem::path dir_;
};

TEST_F(SessionScenes, ListedByFileNameWithTitles) {
  const auto scenes = list_scenes(dir_.string());
  ASSERT_EQ(scenes.size(), 3u);
  EXPECT_EQ(scenes[0].title, "First scene");
  EXPECT_EQ(scenes[1].title, "Second scene");
  EXPECT_EQ(scenes[2].title, "Broken");
  EXPECT_TRUE(list_scenes((dir_ / "absent").string()).empty());
}

TEST_F(SessionScenes, NumberKeysPlayAScene) {
  Session session(list_scenes(dir_.string()));
  // Some state first: a scene starts from the defaults, keeping the HUD size.
  session.handle(key(Key::O));
  session.handle(key(Key::Plus));
  Session::Result r = session.handle(key(Key::Num1));
  EXPECT_TRUE(r.changed);
  EXPECT_EQ(session.state().order, default_order());
  EXPECT_FLOAT_EQ(session.state().hud_scale, kHudScaleStep);
  session.advance(0, nullptr);
  EXPECT_EQ(session.state().caption, "first");
  EXPECT_TRUE(session.needs_time());
  EXPECT_EQ(session.status(), "scene 1/3 First scene | playing (Space skips)");
  session.advance(60, nullptr);
  EXPECT_FALSE(session.needs_time());
  EXPECT_EQ(session.status(), "scene 1/3 First scene | end");
  // L: the next scene, with its step.
  session.handle(key(Key::L));
  session.advance(0, nullptr);
  EXPECT_EQ(session.state().caption, "second");
  EXPECT_EQ(session.status(), "scene 2/3 Second scene | step 1/1: Space for the next");
  session.handle(key(Key::Space));
  session.advance(0, nullptr);
  EXPECT_EQ(session.state().caption, "second, later");
  // Shift+L back to the first; 0 leaves it, caption gone, state kept.
  session.handle(key(Key::L, true));
  session.advance(30, nullptr);
  session.handle(key(Key::Num0));
  EXPECT_TRUE(session.state().caption.empty());
  EXPECT_FALSE(session.state().animation);
  EXPECT_EQ(session.state().mode, Mode::Matrix);
  EXPECT_TRUE(session.status().empty());
}

TEST_F(SessionScenes, BrokenOrMissingScenesAreMessages) {
  Session session(list_scenes(dir_.string()));
  Session::Result r = session.handle(key(Key::Num3));
  EXPECT_NE(r.message.find("03-broken.txt:2: unknown command 'twirl'"), std::string::npos);
  r = session.handle(key(Key::Num7));
  EXPECT_EQ(r.message, "no lecture scene 7 (there are 3)");
  EXPECT_TRUE(Session().handle(key(Key::L)).message.find("no lecture scenes") == 0);
}

// A scene is read whole when it starts: deleting its file mid-scene changes nothing on screen;
// starting it again says what is wrong with the file.
TEST_F(SessionScenes, ASceneFileDeletedWhileItPlaysPlaysOn) {
  Session session(list_scenes(dir_.string()));
  session.handle(key(Key::Num2));
  session.advance(0, nullptr);
  std::filesystem::remove(dir_ / "02-second.txt");
  session.handle(key(Key::Space));
  session.advance(0, nullptr);
  EXPECT_EQ(session.state().caption, "second, later");
  const Session::Result r = session.handle(key(Key::Num2));
  EXPECT_NE(r.message.find("02-second.txt"), std::string::npos) << r.message;
  EXPECT_EQ(session.state().caption, "second, later");  // the viewer goes on as it was
}

// Keys during a scene: at a step they act and the scene waits there; Space then shows the next
// step exactly as written (steps are absolute), so the scene's lines never run on a state they
// were not written for and never fail; a key while it plays takes it to its next step first.
TEST_F(SessionScenes, KeysDuringASceneNeverMakeItFail) {
  write("04-modes.txt",
        "# Modes\nmode euler\nstep\nturn outer 30\nstep\nmode quaternion\n"
        "animate 1 nudge x 5\n");
  Session session(list_scenes(dir_.string()));
  const Session::Result started = session.handle(key(Key::Num4));
  ASSERT_TRUE(started.message.empty()) << started.message;
  session.advance(0, nullptr);
  for (Key k : {Key::M, Key::W, Key::G, Key::M, Key::O}) {  // to matrix, turned, another order
    EXPECT_TRUE(session.handle(key(k)).message.empty()) << key_name(k);
    EXPECT_TRUE(session.advance(0, nullptr).message.empty()) << key_name(k);
  }
  EXPECT_EQ(session.state().mode, Mode::Matrix);
  EXPECT_EQ(session.status(), "scene 4/4 Modes | step 1/2: Space for the next");
  session.handle(key(Key::Space));
  EXPECT_TRUE(session.advance(0, nullptr).message.empty());
  EXPECT_EQ(session.state().mode, Mode::Euler);  // step 2 as written
  EXPECT_DOUBLE_EQ(session.state().angles.x, 30.0);
  session.handle(key(Key::Space));
  EXPECT_TRUE(session.advance(0, nullptr).message.empty());
  EXPECT_EQ(session.status(), "scene 4/4 Modes | playing (Space skips)");
  session.handle(key(Key::W));  // mid-animation: the scene goes to its end first
  EXPECT_TRUE(session.advance(0, nullptr).message.empty());
  EXPECT_EQ(session.status(), "scene 4/4 Modes | end");
  EXPECT_EQ(session.state().mode, Mode::Quaternion);
}

TEST(Session, QuitScreenshotAndStateCommands) {  // NOLINT
  Session session;
  EXPECT_TRUE(session.handle(key(Key::Escape)).quit);
  EXPECT_EQ(session.handle(key(Key::P)).screenshot, "*");
  session.handle(key(Key::W));
  session.handle(key(Key::W, true));
  EXPECT_DOUBLE_EQ(session.state().angles[1], kStepDegrees + kFineStepDegrees);
  session.handle(key(Key::M));
  EXPECT_EQ(session.state().mode, Mode::Quaternion);
  EXPECT_FALSE(session.handle(key(Key::Space)).changed);  // no scene: nothing to step
  EXPECT_TRUE(session.status().empty());
}

}  // namespace
}  // namespace gd
