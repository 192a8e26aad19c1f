// The bundled lecture scenes (assets/scenes) and the frames a state draws as: every scene runs to
// its end, reaches the lecture's results, and its captions fit a 1280x720 frame on one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "app/scenes/lecture_scenes.h"
#include "app/scenes/player.h"
#include "app/scenes/script.h"
#include "app/screen/frame_builder.h"
#include "app/screen/hud.h"
#include "app/screen/palette.h"
#include "app/state/plot_history.h"
#include "app/verbs/keymap.h"
#include "core/euler.h"
#include "core/interpolation.h"
#include "core/matrix_model.h"
#include "core/rate_map.h"

#include <limits>

namespace gd {
namespace {

std::vector<SceneFile> bundled() { return list_scenes(GIMBAL_SCENES_DIR); }

DemoState run_scene(const std::string& path) {
  DemoState s;
  run_script(load_script(path, Mode::Euler), s, nullptr);
  return s;
}

const SceneFile* find(const std::vector<SceneFile>& all, const std::string& title) {
  for (const SceneFile& f : all)
    if (f.title == title) return &f;
  return nullptr;
}

TEST(Scenes, TheLectureScenesRunToTheEnd) {
  const auto all = bundled();
  ASSERT_EQ(all.size(), 10u);
  for (const char* title :
       {"Gimbal lock", "Example 3.1: global vs local", "Three orders, same angles", "Matrix drift",
        "Slerp vs Euler angles", "Why Euler rates explode", "q and -q",
        "Complex numbers turn the plane", "Rotating a vector: q v q^-1", "Turn it yourself"})
    EXPECT_TRUE(find(all, title)) << title;
  for (const SceneFile& f : all) {
    const Script sc = load_script(f.path, Mode::Euler);
    int steps = 0;
    for (const ScriptLine& l : sc.lines)
      steps += (l.action() && l.action()->kind == DriverAction::Kind::Step);
    EXPECT_GE(steps, 1) << f.path;  // each has a step for the Space key
    const DemoState s = run_scene(f.path);
    EXPECT_FALSE(s.animation) << f.path;
    EXPECT_FALSE(s.caption.empty()) << f.path;  // ends on a caption that says what it shows
  }
}

TEST(Scenes, CaptionsFitOneLineAt1280x720) {
  const TextMetrics m = hud_font()->metrics(hud_em_px(720, 1.0f) * 1.1f);
  const float fit = caption_width(1280, m);
  EXPECT_GE(fit, m.measure(std::string(70, 'x')));
  for (const SceneFile& f : bundled())
    for (const ScriptLine& l : load_script(f.path, Mode::Euler).lines)
      if (l.command() && std::string_view(l.command()->name()) == "caption") {
        EXPECT_LE(m.measure(l.command()->text), fit)
            << f.path << ":" << l.line << ": " << l.command()->text;
      }
}

TEST(Captions, GroupsKeepFormulasNumbersAndBracketsWhole) {
  // An equation's chain is whole: a line starting "Ry' = [...]" would say Ry' is that matrix.
  EXPECT_EQ(caption_groups("Local: R = Ry Rx Ry' = [0 -1 0; 1 0 0; 0 0 1], z by +90"),
            (std::vector<std::string>{"Local:", "R = Ry Rx Ry' = [0 -1 0; 1 0 0; 0 0 1],", "z",
                                      "by", "+90"}));
  // The word before an equation's left side keeps with it, where no clause ends between them: a
  // line starting "R = 0.97" would say R is 0.97.
  EXPECT_EQ(
      caption_groups("After: ||R^T R - I|| = 0.61, det R = 0.97, body y"),
      (std::vector<std::string>{"After:", "||R^T R - I|| = 0.61,", "det R = 0.97,", "body", "y"}));
  EXPECT_EQ(caption_groups("Slerp to (160, 50, 160): 127.9\u00b0 in 4 s"),
            (std::vector<std::string>{"Slerp", "to", "(160, 50, 160):", "127.9\u00b0 in", "4 s"}));
  EXPECT_EQ(
      caption_groups("DRIFT EXAGGERATED: 8 mantissa bits (float: 24)"),
      (std::vector<std::string>{"DRIFT", "EXAGGERATED:", "8 mantissa", "bits", "(float: 24)"}));
  // A clause that ends on a number does not glue on the next one.
  EXPECT_EQ(caption_groups("a = 30, b = 40"), (std::vector<std::string>{"a = 30,", "b = 40"}));
}

// Every caption of every bundled scene, at window widths from 640 to 3840, as written and as
// "Earlier: ..." (a key moved the state since): lines break only between groups (each group lies
// whole on one line), and the panel is opaque.
TEST(Captions, NeverBrokenInsideAGroupAtAnySize) {
  const struct {
    int w, h;
  } sizes[] = {{640, 480}, {800, 600}, {1024, 768}, {1280, 720}, {1920, 1080}, {3840, 2160}};
  int captions = 0;
  for (const SceneFile& f : bundled())
    for (const ScriptLine& l : load_script(f.path, Mode::Euler).lines) {
      if (!l.command() || std::string_view(l.command()->name()) != "caption") continue;
      ++captions;
      for (float scale : {1.0f, 2.5f})
        for (bool earlier : {false, true})
          for (const auto& size : sizes) {
            DemoState s;
            s.caption = l.command()->text;
            s.caption_earlier = earlier;
            s.hud_scale = scale;
            const FrameData fr = build_frame(s, *hud_font(), size.w, size.h);
            const auto c = std::find_if(fr.hud.begin(), fr.hud.end(), [](const HudBlock& b) {
              return b.layout_name == "caption";
            });
            ASSERT_NE(c, fr.hud.end());
            EXPECT_EQ(c->panel.a, 1.0f);
            std::string joined;
            for (const HudLine& line : c->lines) joined += (joined.empty() ? "" : "\n") + line.text;
            EXPECT_EQ(joined.rfind("Earlier: ", 0) == 0, earlier) << joined;
            for (const std::string& g : caption_groups(s.caption))
              EXPECT_NE(("\n" + joined + "\n").find(g), std::string::npos)
                  << f.path << ":" << l.line << " at " << size.w << "x" << size.h << " HUD "
                  << scale << ": '" << g << "' broken in\n"
                  << joined;
          }
    }
  EXPECT_GT(captions, 40);
}

// A group wider than the window shrinks the caption's text (down to the legible minimum) instead
// of being split; only where even that is too wide is it broken between its words.
TEST(Captions, AWideGroupShrinksTheTextFirst) {
  DemoState s;
  s.caption = "A matrix [0.123 0.456 0.789; 0.123 0.456 0.789; 0.123 0.456 0.789] on one line";
  const auto caption = [&](int w, int h) {
    const FrameData fr = build_frame(s, *hud_font(), w, h);
    for (const HudBlock& b : fr.hud)
      if (b.layout_name == "caption") return b;
    return HudBlock{};
  };
  const HudBlock wide = caption(1920, 1080), narrow = caption(800, 600);
  const auto has_matrix = [](const HudBlock& b) {
    return std::any_of(b.lines.begin(), b.lines.end(), [](const HudLine& l) {
      return l.text.find("[0.123 0.456 0.789; 0.123 0.456 0.789; 0.123 0.456 0.789]") !=
             std::string::npos;
    });
  };
  EXPECT_TRUE(has_matrix(wide));
  EXPECT_TRUE(has_matrix(narrow));
  // Smaller than the caption's own size at 800x600 (0.036 H x 1.1), not under 3% of the height.
  EXPECT_LT(narrow.size_px, hud_em_px(600, 1.0f) * 1.1f);
  EXPECT_GE(hud_font()->metrics(narrow.size_px).line_height, 0.03f * 600.0f);
  // Too wide even at the minimum: broken between words, no line wider than the window.
  s.caption =
      "[" + std::string(40, 'x') + " " + std::string(40, 'y') + " " + std::string(40, 'z') + "]";
  const HudBlock split = caption(640, 480);
  EXPECT_GT(split.lines.size(), 1u);
  EXPECT_LE(split.rect.z - split.rect.x, 640.0f);
}

// The help names every scene by number and title, at every size from 640x480 and every HUD
// scale, at a legible size, inside the window; its M row names every mode M reaches.
TEST(Help, ListsEverySceneTitleAtEverySize) {
  Overlay overlay;
  for (const SceneFile& f : bundled()) overlay.scenes.push_back(f.title);
  ASSERT_EQ(overlay.scenes.size(), 10u);
  // The M row names every mode M cycles through.
  const std::vector<KeyHelp> rows = key_help();
  const auto m = std::find_if(rows.begin(), rows.end(),
                              [](const KeyHelp& k) { return k.keys == "M / Shift+M"; });
  ASSERT_NE(m, rows.end());
  for (Mode mode : {Mode::Euler, Mode::Quaternion, Mode::Matrix, Mode::Split, Mode::Complex})
    EXPECT_NE(m->what.find(mode_name(mode)), std::string::npos) << mode_name(mode);
  const struct {
    int w, h;
  } sizes[] = {{640, 480},  {800, 600},   {1024, 768},  {1280, 1024}, {1280, 720},
               {1366, 768}, {1920, 1080}, {2560, 1080}, {3840, 2160}};
  for (float scale : {0.5f, 1.0f, 2.5f})
    for (const auto& size : sizes) {
      DemoState s;
      s.help = true;
      s.hud_scale = scale;
      const FrameData f = build_frames(s, *hud_font(), size.w, size.h, overlay)[0];
      const auto help = std::find_if(f.hud.begin(), f.hud.end(),
                                     [](const HudBlock& b) { return b.layout_name == "help"; });
      ASSERT_NE(help, f.hud.end());
      std::string text;
      for (const HudLine& l : help->lines) text += l.text + "\n";
      const std::string where = std::to_string(size.w) + "x" + std::to_string(size.h) + " HUD " +
                                std::to_string(scale) + ":\n" + text;
      for (size_t i = 0; i < overlay.scenes.size(); ++i)
        EXPECT_NE(text.find(std::to_string(i + 1) + " " + overlay.scenes[i]), std::string::npos)
            << overlay.scenes[i] << " at " << where;
      EXPECT_NE(text.find("complex"), std::string::npos) << where;  // the M row's last mode
      // No column starts with the rest of a key's row (a continuation line begins with spaces):
      // in two columns, the right one (where "SCENES" is) starts with a key on the first line.
      ASSERT_GE(help->lines.size(), 2u);
      for (const HudLine& l : help->lines) {
        const size_t col = l.text.find("SCENES");
        if (col == std::string::npos || col == 0) continue;
        ASSERT_GT(help->lines[1].text.size(), col) << where;
        EXPECT_NE(help->lines[1].text[col], ' ') << where;
      }
      EXPECT_GE(hud_font()->metrics(help->size_px).line_height, 0.03f * static_cast<float>(size.h))
          << where;
      EXPECT_TRUE(help->rect.x >= 0 && help->rect.y >= 0 &&
                  help->rect.z <= static_cast<float>(size.w) &&
                  help->rect.w <= static_cast<float>(size.h))
          << where;
    }
}

TEST(Scenes, Example31EndsInBothLectureResults) {
  const auto all = bundled();
  const SceneFile* f = find(all, "Example 3.1: global vs local");
  ASSERT_TRUE(f);
  const DemoState s = run_scene(f->path);
  // Local: R = Ry Rx Ry' = [0 -1 0; 1 0 0; 0 0 1] (rows).
  const glm::mat3 r = s.orientation();
  EXPECT_NEAR(r[1][0], -1.0f, 1e-6f);
  EXPECT_NEAR(r[0][1], 1.0f, 1e-6f);
  EXPECT_NEAR(r[2][2], 1.0f, 1e-6f);
  // The ghost keeps the global result: [0 1 0; -1 0 0; 0 0 1].
  ASSERT_EQ(s.ghosts.size(), 1u);
  EXPECT_NEAR(s.ghosts[0].r[1][0], 1.0f, 1e-6f);
  EXPECT_NEAR(s.ghosts[0].r[0][1], -1.0f, 1e-6f);
}

TEST(Scenes, DriftSkewsThenSnapsBack) {
  const auto all = bundled();
  const SceneFile* f = find(all, "Matrix drift");
  ASSERT_TRUE(f);
  Script sc = load_script(f->path, Mode::Euler);
  // Up to the first step: the drifted matrix the caption describes.
  Script head = sc;
  for (size_t i = 0; i < sc.lines.size(); ++i)
    if ((sc.lines[i].action() && sc.lines[i].action()->kind == DriverAction::Kind::Step)) {
      head.lines.resize(i);
      break;
    }
  DemoState drifted;
  run_script(head, drifted, nullptr);
  EXPECT_EQ(drifted.matrix.exaggerate_bits(), 0);  // plain float: no exaggeration needed
  EXPECT_NEAR(drifted.matrix.orthonormality_error(), 0.61f, 0.01f);
  EXPECT_NEAR(drifted.matrix.det(), 1.43f, 0.01f);
  // Up to the third step: 8 mantissa bits (labelled), skewed as the caption says.
  Script skew = sc;
  int steps = 0;
  for (size_t i = 0; i < sc.lines.size(); ++i)
    if ((sc.lines[i].action() && sc.lines[i].action()->kind == DriverAction::Kind::Step) &&
        ++steps == 3) {
      skew.lines.resize(i);
      break;
    }
  DemoState skewed;
  run_script(skew, skewed, nullptr);
  EXPECT_EQ(skewed.matrix.exaggerate_bits(), 8);
  const glm::mat3& r = skewed.matrix.r();
  const float yz = glm::degrees(std::acos(glm::dot(glm::normalize(r[1]), glm::normalize(r[2]))));
  EXPECT_NEAR(yz, 104.0f, 0.5f);  // the caption's "y to z at 104 deg"
  EXPECT_NEAR(skewed.matrix.orthonormality_error(), 0.34f, 0.005f);  // "||R^T R - I|| = 0.34"
  EXPECT_NEAR(skewed.matrix.det(), 0.97f, 0.005f);                   // "det R = 0.97"
  EXPECT_NE(skewed.caption.find("||R^T R - I|| = 0.34, det R = 0.97"), std::string::npos)
      << skewed.caption;
  // Neither drifted matrix is a rotation: the HUD reads its axis and angle as the nearest
  // rotation's and says so. The scale and skew show: the columns' lengths and angles in the HUD
  // (1.195 for x and z at det 1.43, y to z at 103.6 when skewed), and a white ring on each drawn
  // axis where a unit column's shaft would end.
  const auto white_rings = [](const FrameData& frame) {
    return std::count_if(frame.items.begin(), frame.items.end(), [](const DrawItem& i) {
      return i.mesh == MeshId::Cylinder && i.color == palette::kText;
    });
  };
  for (const auto& [d, lengths, angles] :
       {std::tuple{&drifted, "lengths x 1.195 y 1.000 z 1.195", "angles yz 90.0"},
        std::tuple{&skewed, "lengths x 1.025 y 0.979 z 1.000", "angles yz 103.6\xc2\xb0"}}) {
    EXPECT_FALSE(is_rotation(d->matrix.r()));
    std::string hud;
    const FrameData frame = build_frame(*d, *hud_font(), 1920, 1080);
    for (const HudLine& l : frame.hud[0].lines) hud += l.text + "\n";
    EXPECT_NE(hud.find("not a rotation; nearest rotation:\n  q  w="), std::string::npos) << hud;
    EXPECT_NE(hud.find("\n  axis "), std::string::npos) << hud;
    // No q of the drifted matrix itself (no unit quaternion, its angle not the axis line's).
    EXPECT_EQ(hud.find("\nq  w="), std::string::npos) << hud;
    EXPECT_NE(hud.find(std::string(lengths) + "\n"), std::string::npos) << hud;
    EXPECT_NE(hud.find(std::string("\n") + angles), std::string::npos) << hud;
    EXPECT_NE(hud.find("white rings: where length 1 ends"), std::string::npos) << hud;
    EXPECT_EQ(white_rings(frame), 3);
  }
  const DemoState end = run_scene(f->path);
  EXPECT_LT(end.matrix.orthonormality_error(), 1e-5f);
  // A rotation again: no rings, no lengths.
  const FrameData cured = build_frame(end, *hud_font(), 1920, 1080);
  std::string hud;
  for (const HudLine& l : cured.hud[0].lines) hud += l.text + "\n";
  EXPECT_EQ(hud.find("lengths"), std::string::npos) << hud;
  EXPECT_EQ(white_rings(cured), 0);
}

TEST(Scenes, GimbalLockAndThreeOrders) {
  const DemoState lock = run_scene(find(bundled(), "Gimbal lock")->path);
  EXPECT_EQ(lock.mode, Mode::Split);
  EXPECT_TRUE(lock.follow);
  EXPECT_NEAR(std::fabs(lock.angles[0]), 76.5, 1.0);  // the caption's "about 75 degrees"
  EXPECT_NEAR(std::fabs(lock.angles[2]), 75.7, 1.0);
  const DemoState orders = run_scene(find(bundled(), "Three orders, same angles")->path);
  ASSERT_EQ(orders.ghosts.size(), 2u);
  const glm::mat3 zyx = orders.orientation();
  for (const Ghost& g : orders.ghosts) EXPECT_GT(glm::length(g.r[2] - zyx[2]), 0.1f) << g.label;
  EXPECT_GT(glm::length(orders.ghosts[0].r[2] - orders.ghosts[1].r[2]), 0.1f);
}

// The state at each `step` of a scene, then at its end.
std::vector<DemoState> step_states(const std::string& path) {
  std::vector<DemoState> out;
  DemoState s;
  Player p(load_script(path, Mode::Euler));
  while (!p.finished(s)) {
    p.run(s, std::numeric_limits<long long>::max(), nullptr);
    if (p.paused_at_step()) {
      out.push_back(s);
      p.skip(s);
    }
  }
  out.push_back(s);
  return out;
}

double gain_of(const DemoState& s) { return rate_gain(*rate_map(s.order, s.angles)); }

// The largest |rate| of gimbal k in the history.
double peak_rate(const DemoState& s, int k) {
  double most = 0.0;
  for (const PlotSample& x : s.history.samples)
    if (std::isfinite(x.rates[k])) most = std::max(most, std::fabs(x.rates[k]));
  return most;
}

TEST(Scenes, EulerRatesExplodeAsTheCaptionsSay) {
  const std::vector<DemoState> at = step_states(find(bundled(), "Why Euler rates explode")->path);
  ASSERT_EQ(at.size(), 5u);
  EXPECT_EQ(at[0].plot, PlotKind::Rates);
  EXPECT_NEAR(gain_of(at[0]), 2.7, 0.05);    // "gain x 2.7"
  EXPECT_NEAR(at[1].angles[1], 82.5, 0.05);  // "b = 82.5°"
  EXPECT_NEAR(gain_of(at[1]), 10.8, 0.05);
  EXPECT_NEAR(at[2].angles[1], 85.4, 0.05);  // "Nearest lock (b = 85.4°, gain x 17.7)"
  EXPECT_NEAR(gain_of(at[2]), 17.7, 0.05);
  EXPECT_NEAR(at[2].angles[0] - at[1].angles[0], 53.0, 0.5);  // "outer swung 53° in 0.2 s"
  // "The body turned at 30°/s all along; outer and inner peaked near 375°/s"
  for (const PlotSample& x : at[3].history.samples)
    if (x.joined && x.speed_stack > 1.0) {
      EXPECT_NEAR(x.speed_stack, 30.0, 1e-3);
    }
  EXPECT_NEAR(peak_rate(at[3], 0), 375.0, 3.0);
  EXPECT_NEAR(peak_rate(at[3], 2), 375.0, 3.0);
  EXPECT_LT(peak_rate(at[3], 1), 30.5);
  // "outer Y and inner Z swing by about 160° in 2 s near lock" (from step 1 to two seconds on)
  const auto angles_at = [&](long long tick) {
    for (const PlotSample& x : at[3].history.samples)
      if (x.tick == tick) return x.angles;
    return EulerAngles(1e9);
  };
  const long long t1 = 4 * kTicksPerSecond;  // wait 2, spin 2: step 1
  for (int k : {0, 2})
    EXPECT_NEAR(angles_at(t1 + 2 * kTicksPerSecond)[k] - angles_at(t1)[k], 160.0, 5.0) << k;
  EXPECT_EQ(at[4].plot, PlotKind::Angles);
}

TEST(Scenes, QAndMinusQAsTheCaptionsSay) {
  const std::vector<DemoState> at = step_states(find(bundled(), "q and -q")->path);
  ASSERT_EQ(at.size(), 5u);
  const glm::quat q = at[0].quat.q();
  EXPECT_NEAR(q.w, std::cos(glm::radians(20.0f)), 1e-6f);  // "(cos 20°, 0, sin 20°, 0)"
  EXPECT_NEAR(q.y, std::sin(glm::radians(20.0f)), 1e-6f);
  EXPECT_EQ(at[1].quat.q(), -q);                                  // "-q = (-0.940, 0, -0.342, 0)"
  EXPECT_EQ(glm::mat3_cast(at[1].quat.q()), glm::mat3_cast(q));   // "R is the same"
  EXPECT_NEAR(at[2].last_interpolation->angle_deg, 127.9, 0.05);  // "127.9° in 4 s, a flat 32°/s"
  EXPECT_NEAR(at[2].history.samples.back().speed_body, 0.0, 1e-9);  // the wait after it
  EXPECT_NEAR(at[2].last_interpolation->angle_deg / 4, 32.0, 0.05);
  EXPECT_EQ(*at[3].last_interpolation->way, Way::Long);  // "360 - 127.9 = 232.1°, a flat 58°/s"
  EXPECT_NEAR(at[3].last_interpolation->angle_deg, 232.1, 0.05);
  EXPECT_NEAR(at[3].last_interpolation->angle_deg / 4, 58.0, 0.05);
  // "The long way ends at q, not -q": the end is q itself; the start is nearer -q (the short way
  // would end there).
  EXPECT_EQ(at[3].quat.q(), q);
  EXPECT_LT(glm::dot(at[2].quat.q(), q), 0.0f);
  // "Nlerp the long way: not flat, 3.6 times as fast mid-way as at the ends": at its ends and
  // half-way exactly (2 / (1 + cos 116.05°) = 3.57), and as plotted (the samples nearest the ends
  // fall a little inside them).
  const DemoState& end = at[4];
  EXPECT_EQ(end.last_interpolation->method, InterpMethod::Nlerp);
  const std::optional<QuatPath> path =
      quat_path(glm::dquat(at[3].quat.q()),
                euler_quat<double>(end.order, EulerAngles(160.0, 50.0, 160.0)), Way::Long);
  ASSERT_TRUE(path);
  EXPECT_NEAR(nlerp_speed_deg(*path, 0.5) / nlerp_speed_deg(*path, 0.0), 3.6, 0.05);
  double lo = 1e9, hi = 0.0;
  for (const PlotSample& x : end.history.samples)
    if (x.tick > end.history.now - 5 * kTicksPerSecond && x.speed_body > 1.0) {
      lo = std::min(lo, x.speed_body);
      hi = std::max(hi, x.speed_body);
    }
  EXPECT_NEAR(hi / lo, 3.6, 0.1);
  EXPECT_EQ(end.plot, PlotKind::Speed);
}

TEST(Frames, SingleViewIsOneFrameAndSplitIsFour) {
  DemoState s;
  ASSERT_EQ(build_frames(s, *hud_font(), 1280, 720).size(), 1u);
  EXPECT_EQ(build_frames(s, *hud_font(), 1280, 720)[0].hud.size(), 1u);
  s.help = true;
  // The help replaces the main panel while it shows; the status stays right of it.
  const auto with_help = build_frames(s, *hud_font(), 1280, 720, Overlay{{"A", "B"}, {"status"}});
  ASSERT_EQ(with_help[0].hud.size(), 2u);
  std::string help_text;
  for (const HudLine& l : with_help[0].hud[0].lines) help_text += l.text + "\n";
  EXPECT_NE(help_text.find("1 A"), std::string::npos) << help_text;
  EXPECT_NE(help_text.find("2 B"), std::string::npos) << help_text;
  EXPECT_EQ(with_help[0].hud[0].panel.a, 1.0f);  // opaque
  EXPECT_EQ(with_help[0].hud[1].anchor, Anchor::TopRight);
  EXPECT_LE(with_help[0].hud[0].rect.z, with_help[0].hud[1].rect.x);
  s.help = false;
  s.mode = Mode::Split;
  s.caption = "both";
  s.caption_mode = Mode::Split;  // written for split view, as a script line sets it
  const auto f = build_frames(s, *hud_font(), 1280, 720);
  ASSERT_EQ(f.size(), 4u);
  EXPECT_TRUE(f[0].items.empty());
  EXPECT_EQ(f[1].x, 0);
  EXPECT_EQ(f[1].width, 639);
  EXPECT_EQ(f[2].x, 641);
  EXPECT_EQ(f[2].width, 639);
  EXPECT_EQ(f[1].hud[0].lines[0].text.rfind("EULER GIMBALS", 0), 0u);
  EXPECT_EQ(f[2].hud[0].lines[0].text, "ACCUMULATED QUATERNION");
  EXPECT_FALSE(f[3].clear_first);
  EXPECT_EQ(f[3].hud[0].lines[0].text, "both");
}

TEST(Frames, NewLinesOnlyWhenTheirFlagIsOn) {
  DemoState s;
  const size_t plain = build_frame(s, *hud_font(), 640, 360).hud[0].lines.size();
  const size_t plain_items = build_frame(s, *hud_font(), 640, 360).items.size();
  s.trail = true;
  s.trail_stack = {{0, 0, 0.6f}, {0.1f, 0, 0.6f}};
  s.note = "note";
  s.ghosts.push_back({});
  const FrameData f = build_frame(s, *hud_font(), 640, 360);
  EXPECT_EQ(f.hud[0].lines.size(), plain + 2);
  EXPECT_EQ(f.hud[0].lines.back().text, "note");
  EXPECT_EQ(f.items.size(), plain_items + 3);  // the ghost, the trail's start and end balls
  ASSERT_EQ(f.tubes.size(), 1u);
  EXPECT_EQ(f.tubes[0].points, s.trail_stack);
  // A caption that does not fit is broken into lines; one that fits stays one line.
  s.caption = std::string(100, 'x') + " " + std::string(20, 'y');
  const TextMetrics m = hud_font()->metrics(28.0f);
  EXPECT_EQ(hud_caption(s, m, caption_width(1280, m)).lines.size(), 2u);
  s.caption = "short";
  EXPECT_EQ(hud_caption(s, m, caption_width(1280, m)).lines.size(), 1u);
}

// However long a trail, it is one tube of at most 361 points: a frame's draw calls and triangles
// do not grow with it (they made the viewer's memory grow in a long session).
TEST(Frames, ALongTrailIsOneThinnedTube) {
  DemoState s;
  s.trail = true;
  for (int i = 0; i < static_cast<int>(kMaxTrailPoints); ++i)
    s.trail_stack.push_back({std::cos(i * 0.01f), std::sin(i * 0.01f), 0.6f});
  const size_t plain_items = build_frame(DemoState{}, *hud_font(), 640, 360).items.size();
  const FrameData f = build_frame(s, *hud_font(), 640, 360);
  ASSERT_EQ(f.tubes.size(), 1u);
  EXPECT_LE(f.tubes[0].points.size(), 361u);
  EXPECT_GE(f.tubes[0].points.size(), 300u);
  EXPECT_EQ(f.tubes[0].points.front(), s.trail_stack.front());
  EXPECT_EQ(f.tubes[0].points.back(), s.trail_stack.back());
  EXPECT_EQ(f.items.size(), plain_items + 2);
}

}  // namespace
}  // namespace gd

namespace gd {
namespace {

TEST(Scenes, ComplexAndSandwichScenesReachTheLecturesNumbers) {
  // Section 5, scene 8: before its last step, |z| = 1.5 x |1 + i| = 2.12 at 135 + 45 = 180 deg.
  const std::vector<SceneFile> all = bundled();
  const SceneFile* c = find(all, "Complex numbers turn the plane");
  ASSERT_TRUE(c);
  Script sc = load_script(c->path, Mode::Euler);
  int steps = 0;
  for (size_t i = 0; i < sc.lines.size(); ++i)
    if (sc.lines[i].action() && sc.lines[i].action()->kind == DriverAction::Kind::Step &&
        ++steps == 5) {
      sc.lines.resize(i);
      break;
    }
  DemoState s;
  run_script(sc, s, nullptr);
  EXPECT_NEAR(std::abs(s.z), 1.5 * std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(complex_angle_deg(s.z), 180.0, 1e-6);
  // Example 6.1, scene 9: at its end v is shown again (the four forms had the side to themselves
  // for a step) and q has turned 90 about x, then 60 about (1, 1, 0).
  const SceneFile* r = find(all, "Rotating a vector: q v q^-1");
  ASSERT_TRUE(r);
  const DemoState v = run_scene(r->path);
  ASSERT_TRUE(v.vector);
  EXPECT_FALSE(v.forms);
  const glm::quat want = glm::angleAxis(glm::radians(60.0f), glm::normalize(glm::vec3(1, 1, 0))) *
                         glm::angleAxis(glm::radians(90.0f), glm::vec3(1, 0, 0));
  EXPECT_NEAR(std::fabs(glm::dot(v.quat.q(), want)), 1.0f, 1e-5f);
}

}  // namespace
}  // namespace gd
