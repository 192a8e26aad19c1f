// Spins, interpolation methods, q and -q, the rate map through the app, the plot history and
// the plot panel (app/verbs/verbs_motion.cpp, app/scenes/animation.cpp, app/state/plot_history.h,
// app/screen/plot_panel.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <random>

#include "app/scenes/animation.h"
#include "app/scenes/lecture_scenes.h"
#include "app/scenes/script.h"
#include "app/screen/frame_builder.h"
#include "app/screen/hud.h"
#include "app/screen/palette.h"
#include "app/screen/plot_panel.h"
#include "app/session/session.h"
#include "app/state/plot_history.h"
#include "app/verbs/keymap.h"
#include "core/angles.h"
#include "core/rate_map.h"
#include "script_run.h"

namespace gd {
namespace {

Input key_input(Key k) { return *map_key(k, Mods{}, KeyEvent::Press); }

std::string g17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string vec_words(const glm::dvec3& v) { return g17(v.x) + " " + g17(v.y) + " " + g17(v.z); }

// The stack after one tick of `spin axis W RATE 1/60 s` from `a` in order `o` (euler mode).
EulerAngles after_one_tick(const EulerOrder& o, const EulerAngles& a, const glm::dvec3& w,
                           double rate) {
  return run("order " + o.name() + "\neuler " + vec_words(a) + "\nspin axis " + vec_words(w) + " " +
             g17(rate) + " " + g17(1.0 / kTicksPerSecond) + "\n")
      .angles;
}

TEST(RateMapThroughTheApp, CentralDifferencesOfSpinsAgreeInAllTwelveOrders) {
  // The stack re-solved by `spin` (one tick each way, world frame) against rate_map at the start:
  // (angles(+h) - angles(-h)) / 2h = map w, for |w| = 1.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-179.0, 179.0);
  std::normal_distribution<double> n(0.0, 1.0);
  constexpr double kRate = 0.3;  // deg/s: h = 0.005 degrees in the tick
  const double h = deg_to_rad(kRate / kTicksPerSecond);
  double worst = 0.0;
  int cases = 0;
  for (const EulerOrder& o : all_orders()) {
    for (int k = 0; k < 40; ++k) {
      const EulerAngles a{angle(rng), angle(rng), angle(rng)};
      if (lock_reach(o, a) < 0.1) continue;  // away from lock
      const glm::dvec3 w = glm::normalize(glm::dvec3(n(rng), n(rng), n(rng)));
      const EulerAngles plus = after_one_tick(o, a, w, kRate);
      const EulerAngles minus = after_one_tick(o, a, w, -kRate);
      glm::dvec3 fd;
      for (int i = 0; i < 3; ++i)
        fd[i] = deg_to_rad(std::remainder(plus[i] - minus[i], 360.0)) / (2 * h);
      worst = std::max(worst, glm::length(fd - *rate_map(o, a) * w));
      ++cases;
    }
  }
  std::printf("[ figures  ] rate map vs spin's central differences, %d cases: worst %.3g\n", cases,
              worst);
  EXPECT_GT(cases, 12 * 25);
  EXPECT_LT(worst, 1e-5);
}

TEST(RateMapThroughTheApp, PlottedRatesAreTheMapTimesTheAngularVelocity) {
  const glm::dvec3 w = glm::normalize(glm::dvec3(0.3, 0.8, -0.5));
  constexpr double kRate = 6.0;  // deg/s
  const DemoState s = run("euler 10 40 20\nplot rates\nspin axis " + vec_words(w) + " 6 2\n");
  int checked = 0;
  for (size_t i = 1; i < s.history.samples.size(); ++i) {
    const PlotSample& p = s.history.samples[i - 1];
    const PlotSample& x = s.history.samples[i];
    if (!x.joined || x.tick != p.tick + 1) continue;
    EulerAngles mid;  // the rate of a tick is the map's at its middle, to second order
    for (int k = 0; k < 3; ++k)
      mid[k] = p.angles[k] + 0.5 * std::remainder(x.angles[k] - p.angles[k], 360.0);
    const glm::dvec3 want = *rate_map(s.order, mid) * w * kRate;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(x.rates[k], want[k], 1e-3) << "tick " << x.tick;
    ++checked;
  }
  EXPECT_EQ(checked, 2 * kTicksPerSecond);  // every tick of the spin
}

TEST(RateMapThroughTheApp, PrintStateGivesTheMapTheGainAndNullAtLock) {
  const std::string at80 = state_json(run("euler 0 80 0\n"));
  EXPECT_NE(at80.find("\"rate_map\": [[0, 1, 5.67128182], [1, 0, 0], [0, 0, 5.75877048]], "
                      "\"rate_gain\": 8.11314044"),
            std::string::npos)
      << at80;
  const std::string locked = state_json(run("euler 0 90 0\n"));
  EXPECT_NE(locked.find("\"rate_map\": null, \"rate_gain\": null"), std::string::npos) << locked;
  EXPECT_NE(locked.find("\"last_interpolation\": null"), std::string::npos) << locked;
}

// The angle the body turned, summed from the history's speeds.
double turned_deg(const DemoState& s) {
  double sum = 0.0;
  for (const PlotSample& x : s.history.samples)
    if (x.joined) sum += x.speed_body / kTicksPerSecond;
  return sum;
}

TEST(Interpolate, TheLongWayTurnsThreeSixtyLessTheShortBothWays) {
  const std::string a = "100 20 -30", b = "-40 60 10";
  for (const auto& [from, to] : {std::pair{a, b}, std::pair{b, a}}) {
    const std::string start = "mode quaternion\ninterpolate 1 " + from + "\n";
    const DemoState s = run(start + "interpolate 3 " + to + " short\n");
    const DemoState l = run(start + "interpolate 3 " + to + " long\n");
    ASSERT_TRUE(s.last_interpolation && l.last_interpolation);
    EXPECT_EQ(*s.last_interpolation->way, Way::Short);
    EXPECT_EQ(*l.last_interpolation->way, Way::Long);
    const double short_deg = s.last_interpolation->angle_deg;
    EXPECT_GT(short_deg, 1.0);
    EXPECT_LT(short_deg, 180.0);
    EXPECT_NEAR(l.last_interpolation->angle_deg, 360.0 - short_deg, 1e-4) << from << " -> " << to;
    // And the body did turn that far: the last 3 s of speeds (the history holds 10).
    const auto last3 = [](DemoState d) {
      while (d.history.samples.front().tick < d.history.now - 3 * kTicksPerSecond)
        d.history.samples.pop_front();
      d.history.samples.front().joined = false;
      return turned_deg(d);
    };
    EXPECT_NEAR(last3(s), short_deg, 1e-2);
    EXPECT_NEAR(last3(l), 360.0 - short_deg, 1e-2);
    // Both end at the same rotation, q and -q apart.
    EXPECT_NEAR(std::fabs(glm::dot(s.quat.q(), l.quat.q())), 1.0f, 1e-6f);
    EXPECT_LT(glm::dot(s.quat.q(), l.quat.q()), 0.0f);
  }
}

TEST(Interpolate, TheQuaternionsSignStaysContinuous) {
  for (const char* line :
       {"spin y 90 8", "interpolate 3 -40 60 10 long", "interpolate 3 170 0 0"}) {
    DemoState s = run("mode quaternion\nrotate x 30\nnegate\n");
    apply(s, *parse_line(line).command());
    ASSERT_TRUE(s.animation) << line;
    glm::quat prev = s.quat.q();
    while (s.animation) {
      advance_animation(s);
      EXPECT_GT(glm::dot(prev, s.quat.q()), 0.99f) << line;
      prev = s.quat.q();
    }
  }
}

double spread(const DemoState& s, long long since) {
  double lo = 1e9, hi = 0.0;
  for (const PlotSample& x : s.history.samples) {
    if (x.tick <= since || !x.joined) continue;
    lo = std::min(lo, x.speed_body);
    hi = std::max(hi, x.speed_body);
  }
  return hi / lo;
}

TEST(Interpolate, SlerpIsFlatNlerpAndTheEulerLerpAreNot) {
  const std::string start = "mode quaternion\nrotate y 40\n";
  const DemoState slerp = run(start + "interpolate 4 160 50 160 slerp\n");
  const DemoState nlerp = run(start + "interpolate 4 160 50 160 nlerp\n");
  const DemoState euler = run(start + "interpolate 4 160 50 160 euler\n");
  EXPECT_LT(spread(slerp, 0) - 1.0, 1e-3);
  EXPECT_GT(spread(nlerp, 0), 1.3);  // 127.9 degrees: about 1.4
  EXPECT_GT(spread(euler, 0), 1.3);
  EXPECT_EQ(slerp.last_interpolation->method, InterpMethod::Slerp);
  EXPECT_EQ(nlerp.last_interpolation->method, InterpMethod::Nlerp);
  EXPECT_EQ(euler.last_interpolation->method, InterpMethod::Euler);
  EXPECT_FALSE(euler.last_interpolation->way);
  EXPECT_NE(state_json(euler).find("{\"method\": \"euler\", \"way\": null, \"angle_deg\": "),
            std::string::npos);
  // All three end at the orientation those angles give.
  const glm::quat end = euler_quat(default_order(), EulerAngles(160.0, 50.0, 160.0));
  for (const DemoState* d : {&slerp, &nlerp, &euler})
    EXPECT_NEAR(std::fabs(glm::dot(d->quat.q(), end)), 1.0f, 1e-6f);
  // nlerp and slerp follow one path, so they turn by the same total.
  EXPECT_NEAR(turned_deg(nlerp), slerp.last_interpolation->angle_deg, 1e-2);
  EXPECT_NEAR(turned_deg(euler), euler.last_interpolation->angle_deg, 1e-2);
}

TEST(Interpolate, TheOldFormKeepsItsMeaningInEveryMode) {
  const DemoState e = run("interpolate 2 160 50 160\n");
  EXPECT_EQ(e.last_interpolation->method, InterpMethod::Euler);  // the stack lerped its angles
  EXPECT_EQ(e.angles, EulerAngles(160.0, 50.0, 160.0));
  const DemoState q = run("mode split\ninterpolate 2 160 50 160\n");
  EXPECT_EQ(q.last_interpolation->method, InterpMethod::Slerp);
  EXPECT_EQ(*q.last_interpolation->way, Way::Short);
  EXPECT_EQ(q.angles, EulerAngles(160.0, 50.0, 160.0));
}

TEST(Interpolate, InEulerModeSlerpReSolvesTheStackContinuously) {
  DemoState s = run("euler 10 20 30\n");
  apply(s, *parse_line("interpolate 2 160 50 160 slerp long").command());
  EulerAngles prev = s.angles;
  while (s.animation) {
    advance_animation(s);
    const glm::mat3 stack = euler_matrix(s.order, s.angles);
    const glm::mat3 q = glm::mat3_cast(s.quat.q());
    for (int c = 0; c < 3; ++c) EXPECT_LT(glm::length(stack[c] - q[c]), 1e-5f);
    for (int k = 0; k < 3; ++k)
      EXPECT_LT(std::fabs(std::remainder(s.angles[k] - prev[k], 360.0)), 15.0);
    prev = s.angles;
  }
  EXPECT_EQ(s.last_interpolation->method, InterpMethod::Slerp);
}

TEST(Interpolate, BadMethodsAndTheLongWayToTheSameRotation) {
  EXPECT_NE(error_of("interpolate 2 1 2 3 squad\n")
                .find("t.txt:1: bad interpolation method 'squad': expected slerp, nlerp or euler"),
            std::string::npos);
  EXPECT_NE(error_of("interpolate 2 1 2 3 slerp nlerp\n").find("bad interpolation method 'nlerp'"),
            std::string::npos);
  EXPECT_NE(error_of("interpolate 2 1 2 3 euler long\n").find("has no short or long way"),
            std::string::npos);
  EXPECT_NE(error_of("interpolate 0 1 2 3\n").find("bad duration '0' for 'interpolate'"),
            std::string::npos);
  EXPECT_NE(error_of("interpolate 2 0 0 0 long\n")
                .find("t.txt:1: 'interpolate': the start and the end are the same rotation"),
            std::string::npos);
  EXPECT_EQ(
      error_of("interpolate 2 0 0 0 short\nmode quaternion\ninterpolate 1 1 2 3 long nlerp\n"), "");
}

TEST(Spin, TurnsAtASteadyRateInTheCurrentFrame) {
  for (const char* frame : {"global", "local"}) {
    const std::string start = std::string("mode quaternion\nframe ") + frame + "\nrotate y 90\n";
    const DemoState spun = run(start + "spin x 30 2\n");
    const DemoState rotated = run(start + "rotate x 60\n");
    EXPECT_NEAR(std::fabs(glm::dot(spun.quat.q(), rotated.quat.q())), 1.0f, 1e-6f) << frame;
    EXPECT_LT(spread(spun, 0) - 1.0, 1e-3);
    EXPECT_NEAR(spun.history.samples.back().speed_body, 30.0, 1e-2);
  }
  // spin axis: the axis is normalised; in euler mode the stack follows continuously.
  const DemoState e = run("spin axis 0 0 2 45 2\n");
  EXPECT_NEAR(e.angles[2], 90.0, 1e-9);  // YXZ: a turn about world Z at zero is the inner gimbal's
}

TEST(Spin, BadInputIsAnErrorNamingTheLine) {
  const std::pair<const char*, const char*> cases[] = {
      {"spin x 30 0\n", "t.txt:1: bad duration '0' for 'spin'"},
      {"spin x 30 -1\n", "t.txt:1: bad duration '-1' for 'spin'"},
      {"spin y nan 2\n", "t.txt:1: bad rate 'nan'"},
      {"spin z 5000 2\n", "t.txt:1: bad rate '5000'"},
      {"spin axis 0 0 0 30 2\n", "t.txt:1: 'spin axis': the axis (0, 0, 0) is zero"},
      {"spin axis 1 inf 0 30 2\n", "t.txt:1: bad spin axis component 'inf'"},
      {"spin w 30 2\n", "t.txt:1: bad axis 'w': expected x, y or z (or 'axis X Y Z')"},
      {"spin x 30\n", "t.txt:1: 'spin' takes 3 arguments, or 6 after 'axis'"},
      {"negate\n", "t.txt:1: 'negate' negates the accumulated quaternion"},
      {"plot wobble\n", "t.txt:1: bad plot 'wobble'"},
  };
  for (const auto& [text, want] : cases)
    EXPECT_NE(error_of(text).find(want), std::string::npos) << text << error_of(text);
}

TEST(Negate, TheSameRotationWithEverySignFlipped) {
  const DemoState before = run("mode quaternion\nrotate y 40\n");
  const DemoState after = run("negate\n", before);
  EXPECT_EQ(after.quat.q(), -before.quat.q());
  EXPECT_EQ(glm::mat3_cast(after.quat.q()), glm::mat3_cast(before.quat.q()));
  // The HUD says so and shows both: -q in its q lines, q in the note.
  const HudBlock b = hud_main(after, Mode::Quaternion, 20.0f, false);
  std::string all;
  for (const HudLine& l : b.lines) all += l.text + "\n";
  EXPECT_NE(all.find("w=-0.940"), std::string::npos) << all;
  EXPECT_NE(all.find("-q: every component"), std::string::npos) << all;
  EXPECT_NE(all.find("q was w=0.940"), std::string::npos) << all;
  // The plot does not break: the rotation did not change.
  EXPECT_EQ(after.history.samples.size(), before.history.samples.size());
}

TEST(PlotHistory, BoundedClearedAndBrokenWhereACommandJumps) {
  DemoState s = run("plot angles\nspin y 30 30\n");
  EXPECT_EQ(s.history.now, 30 * kTicksPerSecond);
  EXPECT_LE(s.history.samples.size(), static_cast<size_t>(kPlotTicks + 1));
  EXPECT_LE(s.history.samples.front().tick, s.history.now - kPlotTicks);
  s = run("wait 600\n", s);  // a long wait costs no more samples than the chart shows
  EXPECT_EQ(s.history.now, 630 * kTicksPerSecond);
  EXPECT_LE(s.history.samples.size(), static_cast<size_t>(kPlotTicks + 2));
  EXPECT_EQ(s.history.samples.back().rates, glm::dvec3(0.0));
  s = run("euler 10 20 30\n", s);
  const PlotSample& jump = s.history.samples.back();
  EXPECT_FALSE(jump.joined);
  EXPECT_EQ(jump.tick, s.history.now);
  EXPECT_TRUE(std::isnan(jump.rates[0]));
  EXPECT_EQ(jump.angles, EulerAngles(10.0, 20.0, 30.0));
  EXPECT_EQ(run("reset\n", s).history.samples.size(), 1u);  // the reset state only
  const DemoState d = run("defaults\n", s);
  EXPECT_EQ(d.plot, PlotKind::Off);
  EXPECT_LE(d.history.samples.size(), 1u);
}

TEST(PlotHistory, QuaternionModeReadsTheAnglesBackContinuously) {
  // A spin past the lock read back in quaternion mode: no jump of 180 in outer and inner.
  const DemoState s = run("mode quaternion\nplot angles\nspin axis 1 0 0.08 30 6\n");
  for (size_t i = 1; i < s.history.samples.size(); ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_LT(std::fabs(std::remainder(
                    s.history.samples[i].angles[k] - s.history.samples[i - 1].angles[k], 360.0)),
                10.0);
}

// The series strokes of a plot: inside its chart, in the series' colour.
std::vector<const Stroke*> strokes_coloured(const PlotPanel& p, const glm::vec4& c) {
  std::vector<const Stroke*> out;
  for (const Stroke& s : p.strokes)
    if (s.color == c) out.push_back(&s);
  return out;
}

TEST(PlotPanel, AnglesBreakAtTheWrapAndEachGimbalHasItsOwnDash) {
  const DemoState s = run("plot angles\nspin y 90 8\n");  // the outer Y wraps twice
  const PlotPanel p = plot_panel(s, *hud_font(), 20.0f, 20.0f, 1280, 720, 10.0f, 700.0f);
  const std::vector<const Stroke*> outer = strokes_coloured(p, palette::axis(Axis::Y));
  ASSERT_GE(outer.size(), 4u);  // its legend sample and three runs
  float chart_h = 0.0f;
  for (const Fill& f : p.fills) chart_h = std::max(chart_h, f.rect.w - f.rect.y);
  for (const Stroke* st : outer)
    for (size_t i = 1; i < st->points.size(); ++i)
      EXPECT_LT(std::fabs(st->points[i].y - st->points[i - 1].y), 0.1f * chart_h);  // no vertical
  // Solid outer, dashed middle, dotted inner: distinguishable without colour.
  const float w = outer[0]->width;
  EXPECT_EQ(outer[0]->dash, 0.0f);
  EXPECT_EQ(strokes_coloured(p, palette::axis(Axis::X))[0]->dash, 3.0f * w);
  EXPECT_EQ(strokes_coloured(p, palette::axis(Axis::Z))[0]->dash, 1.0f * w);
  EXPECT_GE(w, 2.0f);
  // Axis labels with units.
  std::string text;
  for (const HudBlock& b : p.text) text += b.lines[0].text + "|";
  for (const char* want :
       {"Euler angles, \xc2\xb0|", "180|", "-180|", "-10 s|", "now|", "outer Y|"})
    EXPECT_NE(text.find(want), std::string::npos) << want << " in " << text;
}

TEST(PlotPanel, TheNearLockBandIsMarked) {
  const auto band = [](const PlotPanel& p) {
    int n = 0;
    for (const Fill& f : p.fills) n += f.color.r == palette::kLock.r && f.color.a < 1.0f;
    return n;
  };
  const DemoState near = run("plot rates\nspin axis 1 0 0.08 30 6\n");
  const DemoState far = run("plot rates\nspin x 10 2\n");
  // The legend's swatch, and across the chart where the path passed near lock.
  EXPECT_EQ(band(plot_panel(far, *hud_font(), 20, 20, 1280, 720, 10, 700)), 1);
  EXPECT_EQ(band(plot_panel(near, *hud_font(), 20, 20, 1280, 720, 10, 700)), 2);
}

TEST(PlotPanel, IsAPanelOfTheLayoutAboveTheCaption) {
  DemoState s = run("plot speed\ncaption A caption\ninterpolate 2 100 0 0\n");
  const std::vector<FrameData> f = build_frames(s, *hud_font(), 1280, 720);
  glm::vec4 plot{0.0f}, caption{0.0f}, hud{0.0f};
  for (const NamedRect& p : f[0].panels) {
    if (p.name == "plot") plot = p.rect;
    if (p.name == "caption") caption = p.rect;
    if (p.name == "hud") hud = p.rect;
  }
  ASSERT_GT(plot.z, plot.x);
  EXPECT_LE(plot.w, caption.y);
  // The HUD keeps its size: it ends above the plot (under it, or across the window), or the plot
  // starts right of it.
  EXPECT_TRUE(hud.w <= plot.y || hud.z <= plot.x)
      << "hud " << hud.x << " " << hud.y << " " << hud.z << " " << hud.w << ", plot " << plot.x
      << " " << plot.y << " " << plot.z << " " << plot.w;
  EXPECT_FALSE(f[0].strokes.empty());
  s.help = true;  // the help overlay is modal: no plot under it
  const std::vector<FrameData> with_help = build_frames(s, *hud_font(), 1280, 720);
  for (const NamedRect& p : with_help[0].panels) EXPECT_NE(p.name, "plot");
}

TEST(Hud, TheGainShowsBesideTheLockBarWhileAPlotShows) {
  const auto lines = [](const DemoState& s, bool compact) {
    std::vector<std::string> out;
    for (const HudLine& l : hud_main(s, Mode::Euler, 20.0f, compact).lines) out.push_back(l.text);
    return out;
  };
  const DemoState near = run("euler 0 80 0\n");
  for (const std::string& l : lines(near, false)) EXPECT_EQ(l.find("gain"), std::string::npos) << l;
  for (bool compact : {false, true}) {
    const std::vector<std::string> with = lines(run("plot rates\n", near), compact);
    const auto lock = std::find_if(with.begin(), with.end(),
                                   [](const std::string& l) { return l.rfind("lock ", 0) == 0; });
    ASSERT_NE(lock, with.end());
    EXPECT_EQ(*(lock + 1), "gain x 8.11");
  }
  const std::vector<std::string> at_lock = lines(run("euler 0 90 0\nplot rates\n"), true);
  EXPECT_NE(std::find(at_lock.begin(), at_lock.end(), "gain: none at lock"), at_lock.end());
}

// The history moves on only with scene time: a key's jump, then the viewer's idle time, leave the
// chart as it was (no frames needed, the same samples, the same clock).
TEST(Session, APlotHoldsStillWhileNothingMoves) {
  Session session;
  EXPECT_EQ(session.handle(*parse_line("plot rates").command()).note, "plot: rates");
  EXPECT_FALSE(session.needs_time());  // nothing moved yet: no frames needed
  session.handle(*parse_line("nudge x 5").command());
  EXPECT_FALSE(session.needs_time());
  const PlotHistory before = session.state().history;
  session.advance(2 * kPlotTicks, nullptr);
  EXPECT_EQ(session.state().history.now, before.now);
  EXPECT_EQ(session.state().history.samples.size(), before.samples.size());
  // An animation is scene time: it moves the history on, and then it rests again.
  session.handle(*parse_line("spin axis 1 0 0 30 1").command());
  EXPECT_TRUE(session.needs_time());
  session.advance(kTicksPerSecond, nullptr);
  EXPECT_EQ(session.state().history.now, before.now + kTicksPerSecond);
  EXPECT_FALSE(session.needs_time());
}

// Scene 6 stopped at its rates peak (step 4): a minute of the viewer's time later the peak and
// the chart's scale are where they were.
TEST(Session, SceneSixPeakIsStillThereAMinuteLater) {
  Session session(list_scenes(GIMBAL_SCENES_DIR));
  session.handle(key_input(Key::Num6));
  for (int presses = 0; presses < 10; ++presses) {
    session.advance(std::numeric_limits<long long>::max() / 4, nullptr);
    if (session.status().find("step 4/") != std::string::npos) break;
    session.handle(key_input(Key::Space));
  }
  ASSERT_NE(session.status().find("step 4/"), std::string::npos) << session.status();
  const auto peak = [&] {
    double most = 0;
    for (const PlotSample& x : session.state().history.samples)
      if (x.joined)
        for (int k = 0; k < 3; ++k) most = std::max(most, std::fabs(x.rates[k]));
    return most;
  };
  const double at_step = peak();
  EXPECT_GT(at_step, 300.0);  // "outer and inner peaked near 375 deg/s"
  const auto samples = session.state().history.samples.size();
  const long long now = session.state().history.now;
  EXPECT_FALSE(session.needs_time());
  for (int second = 0; second < 60; ++second) session.advance(kTicksPerSecond, nullptr);
  EXPECT_EQ(peak(), at_step);
  EXPECT_EQ(session.state().history.samples.size(), samples);
  EXPECT_EQ(session.state().history.now, now);
}

}  // namespace
}  // namespace gd
