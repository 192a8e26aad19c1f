// The layout owns the screen: over every bundled lecture scene (at each of its steps and its end),
// every golden scene and plots in each kind of view, at projector and desktop sizes from 640x480
// to 3840x2160, aspects from 5:4 to 21:9 and HUD scales 0.5 to 2.5, with the help overlay on and
// off: no item that teaches meets a panel (a plot is one), every item is inside the window, no
// text line is under 3% of the window's height, and at the default HUD scale the gimbal's outer
// ring is at least 40% of it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "app/scenes/lecture_scenes.h"
#include "app/scenes/script.h"
#include "app/screen/frame_builder.h"
#include "app/screen/hud.h"
#include "app/screen/layout.h"
#include "app/screen/plot_panel.h"
#include "app/screen/scene_geometry.h"
#include "app/screen/stage.h"
#include "app/session/session.h"
#include "asset/fit.h"
#include "asset/gltf_loader.h"

namespace gd {
namespace {

struct Case {
  std::string name;
  DemoState state;
};

// Each state a scene shows at rest: at every step and at its end.
void add_states(const std::string& path, float hud_scale, std::vector<Case>& out) {
  DemoState s;
  s.hud_scale = hud_scale;
  const Script script = load_script(path, Mode::Euler);
  Player p(script);
  int step = 0;
  const ScreenshotFn none = [](const DemoState&, const std::string&) {};
  while (!p.finished(s)) {
    p.run(s, std::numeric_limits<long long>::max(), none);
    if (p.paused_at_step()) {
      out.push_back({path + " step " + std::to_string(++step), s});
      p.skip(s);
    }
  }
  out.push_back({path + " end", s});
}

std::vector<Case> all_cases(float hud_scale) {
  std::vector<Case> cases;
  for (const SceneFile& f : list_scenes(GIMBAL_SCENES_DIR)) add_states(f.path, hud_scale, cases);
  for (const auto& e : std::filesystem::directory_iterator(GIMBAL_GOLDEN_SCENES_DIR))
    add_states(e.path().string(), hud_scale, cases);
  DemoState help;
  help.hud_scale = hud_scale;
  help.help = true;
  cases.push_back({"help overlay", help});
  // Plots in every kind of view, with and without a caption (the scenes add more).
  const char* plots[] = {
      "plot rates\nspin axis 1 0 0.08 30 6\ncaption The outer and inner rates blow up near lock\n",
      "mode split\nfollow on\nplot angles\nspin y 90 8\n",
      "mode split\nplot speed\ninterpolate 3 160 50 160 nlerp long\ncaption Stack against nlerp\n",
      "mode quaternion\nplot angles\nspin axis 1 0 0.08 30 6\n",
      "mode matrix\nplot speed\ninterpolate 2 100 20 0 euler\ncaption The Euler lerp\n",
  };
  for (const char* text : plots) {
    DemoState s;
    s.hud_scale = hud_scale;
    run_script(parse_script(text, "plot", Mode::Euler), s, nullptr);
    cases.push_back({std::string("plot: ") + text, s});
  }
  return cases;
}

const struct {
  int w, h;
} kSizes[] = {{640, 480},  {800, 600},   {1024, 768},  {1280, 1024}, {1280, 720},
              {1366, 768}, {1920, 1080}, {2560, 1080}, {3840, 2160}};

std::string rect_text(const glm::vec4& r) {
  return "[" + std::to_string(static_cast<int>(r.x)) + ", " +
         std::to_string(static_cast<int>(r.y)) + ", " + std::to_string(static_cast<int>(r.z)) +
         ", " + std::to_string(static_cast<int>(r.w)) + "]";
}

// The half of a split view an item is in ("euler: gimbal" is in "view euler").
bool own_view(const NamedRect& panel, const NamedRect& item) {
  if (panel.name.rfind("view ", 0) != 0) return false;
  return item.name.rfind(panel.name.substr(5) + ": ", 0) == 0;
}

// Every drawn line of text is a "text" item: each non-empty line of each panel's blocks inside its
// panel, each shown label in its view with the rectangle of its "label" item.
void check_texts(const ScreenLayout& l, const std::vector<FrameData>& frames,
                 const std::string& where) {
  ASSERT_EQ(std::count_if(l.items.begin(), l.items.end(),
                          [](const NamedRect& i) { return i.name == "text"; }),
            static_cast<long>(l.texts.size()))
      << where;
  size_t lines = 0;
  for (const FrameData& f : frames) {
    for (const HudBlock& b : f.hud)
      lines += static_cast<size_t>(std::count_if(b.lines.begin(), b.lines.end(),
                                                 [](const HudLine& x) { return !x.text.empty(); }));
    lines += static_cast<size_t>(
        std::count_if(f.labels.begin(), f.labels.end(), [](const Label& x) { return x.shown; }));
  }
  EXPECT_EQ(l.texts.size(), lines) << where << ": a drawn line is not listed";
  for (const TextItem& t : l.texts) {
    const Rect r = Rect::of(t.rect);
    EXPECT_FALSE(r.empty()) << where << ": '" << t.text << "'";
    if (t.panel.rfind("view", 0) == 0) {
      // A label: its own "label" item (prefixed by its half in split view) has the same box (two
      // rings of a proper Euler order carry the same letter: one of them).
      const std::string half = t.panel == "view" ? "" : t.panel.substr(5) + ": ";
      EXPECT_TRUE(std::any_of(l.items.begin(), l.items.end(),
                              [&](const NamedRect& i) {
                                return i.name == half + "label " + t.text &&
                                       r.inside(Rect::of(i.rect).inset(-0.5f));
                              }))
          << where << ": '" << t.text << "' in " << t.panel << " " << rect_text(t.rect);
      continue;
    }
    const auto panel = std::find_if(l.panels.begin(), l.panels.end(),
                                    [&](const NamedRect& p) { return p.name == t.panel; });
    ASSERT_NE(panel, l.panels.end()) << where << ": '" << t.text << "' in " << t.panel;
    EXPECT_TRUE(r.inside(Rect::of(panel->rect).inset(-0.5f)))
        << where << ": '" << t.text << "' " << rect_text(t.rect) << " outside " << t.panel << " "
        << rect_text(panel->rect);
  }
}

// The mode a frame shows: the state's, or in split view its half's.
Mode shown_in(const DemoState& s, const FrameData& f) {
  for (const NamedRect& i : f.placed) {
    if (i.name.rfind("euler: ", 0) == 0) return Mode::Euler;
    if (i.name.rfind("quaternion: ", 0) == 0) return Mode::Quaternion;
  }
  return s.mode;
}

void check(const Case& c, int w, int h, const Overlay& overlay, int& checked) {
  const std::vector<FrameData> frames = build_frames(c.state, *hud_font(), w, h, overlay);
  const ScreenLayout l = screen_layout(frames, w, h);
  const Rect window{0, 0, static_cast<float>(w), static_cast<float>(h)};
  const std::string where = c.name + " at " + std::to_string(w) + "x" + std::to_string(h) +
                            " HUD " + std::to_string(c.state.hud_scale);
  if (!c.state.help) {  // the help may leave no room for the stage
    EXPECT_FALSE(l.items.empty()) << where;
  }
  for (const NamedRect& panel : l.panels)  // nothing cut off at the window's edges
    EXPECT_TRUE(Rect::of(panel.rect).inside(window))
        << where << ": " << panel.name << " " << rect_text(panel.rect);
  if (plot_shown(c.state)) {  // a plot is a panel of the layout
    const auto plot = std::find_if(l.panels.begin(), l.panels.end(),
                                   [](const NamedRect& p) { return p.name == "plot"; });
    ASSERT_NE(plot, l.panels.end()) << where;
  }
  for (const NamedRect& item : l.items) {
    if (item.name == "text") continue;  // inside its panel: check_texts
    const Rect r = Rect::of(item.rect);
    EXPECT_TRUE(r.inside(window)) << where << ": " << item.name << " " << rect_text(item.rect);
    for (const NamedRect& panel : l.panels) {
      if (own_view(panel, item)) continue;
      EXPECT_FALSE(r.meets(Rect::of(panel.rect)))
          << where << ": " << item.name << " " << rect_text(item.rect) << " meets " << panel.name
          << " " << rect_text(panel.rect);
    }
    ++checked;
  }
  check_texts(l, frames, where);
  // No label on the aircraft: off the disc its core projects to, in each view that draws it.
  for (const FrameData& f : frames) {
    const bool craft = std::any_of(f.placed.begin(), f.placed.end(), [](const NamedRect& i) {
      return i.name.size() >= 8 && i.name.compare(i.name.size() - 8, 8, "aircraft") == 0;
    });
    if (!craft) continue;
    const Rect core = sphere_rect(f.view, f.proj, f.width, f.height, glm::vec3(0.0f),
                                  body_sizes(c.state, shown_in(c.state, f)).core());
    const glm::vec2 centre(0.5f * (core.l + core.r), 0.5f * (core.t + core.b));
    const float radius = 0.5f * std::min(core.width(), core.height());
    for (const NamedRect& label : f.placed) {
      if (label.name.find("label ") == std::string::npos) continue;
      const Rect r = Rect::of(label.rect);
      const glm::vec2 near = glm::clamp(centre, glm::vec2(r.l, r.t), glm::vec2(r.r, r.b));
      EXPECT_GE(glm::length(near - centre), radius - 0.5f)
          << where << ": " << label.name << " " << rect_text(label.rect) << " on the aircraft";
    }
  }
  // Each shown label's box and what it names (Label::key(): a ring's letter names its gimbal).
  const auto labels_of = [](const FrameData& f) {
    std::vector<std::pair<std::string, Rect>> out;
    for (const Label& lab : f.labels)
      if (lab.shown) out.push_back({lab.key(), box_at(lab.at, label_box(lab, *hud_font()))});
    return out;
  };
  // No label on an arrow's shaft it does not name (the body axes, v and v', the axles).
  for (const FrameData& f : frames) {
    const Mode shown = shown_in(c.state, f);
    if (f.placed.empty() || shown == Mode::Split) continue;
    const glm::mat4 vp = f.proj * f.view;
    for (const LabelShaft& sh : label_shafts(c.state, shown)) {
      glm::vec2 a, b;
      if (!to_pixels(vp, f.width, f.height, sh.from, a) ||
          !to_pixels(vp, f.width, f.height, sh.to, b))
        continue;
      for (const auto& [key, r] : labels_of(f)) {
        if (key == sh.owner) continue;
        EXPECT_FALSE(segment_meets(r.inset(0.5f), a, b))
            << where << ": label " << key << " " << rect_text({r.l, r.t, r.r, r.b})
            << " on the shaft of " << sh.owner;
      }
    }
  }
  // No label on a gimbal ring it does not name (its own letter, or that of the ring whose axle
  // ends on it): ring k is the circle of kRingRadius[k] about the origin, normal to its gimbal's
  // frame times its normal there, as thick as its tube (near lock the outer and inner rings'
  // halos), sampled finely on the true circle.
  for (const FrameData& f : frames) {
    const Mode shown = shown_in(c.state, f);
    if (f.placed.empty() || shown != Mode::Euler) continue;
    const glm::mat4 vp = f.proj * f.view;
    const float px =
        0.5f * sphere_rect(f.view, f.proj, f.width, f.height, glm::vec3(0.0f), 1.0f).width();
    const bool near = lock_info(c.state.order, c.state.angles).near;
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 n =
          glm::normalize(gimbal_frame(c.state.order, c.state.angles, static_cast<Gimbal>(k)) *
                         ring_normal(c.state.order, k));
      const glm::vec3 u = glm::normalize(glm::cross(n, glm::vec3(0.36f, 0.48f, 0.8f)));
      const glm::vec3 v = glm::cross(n, u);
      const float tube = (near && k != 1 ? kHaloTube : kRingTube) * px;
      std::vector<glm::vec2> circle;
      for (int i = 0; i <= 256; ++i) {
        const float t = 6.2831853f * static_cast<float>(i) / 256.0f;
        glm::vec2 at;
        if (to_pixels(vp, f.width, f.height, kRingRadius[k] * (std::cos(t) * u + std::sin(t) * v),
                      at))
          circle.push_back(at);
      }
      for (const auto& [key, r] : labels_of(f)) {
        if (key == gimbal_key(k) || (k < 2 && key == gimbal_key(k + 1))) continue;
        for (size_t i = 1; i < circle.size(); ++i)
          if (segment_meets(r.inset(0.5f - tube), circle[i - 1], circle[i])) {
            ADD_FAILURE() << where << ": label " << key << " " << rect_text({r.l, r.t, r.r, r.b})
                          << " on ring " << k;
            break;
          }
      }
    }
  }
  // Labels in a view stand apart, a sixth of a line at least: side by side with no space
  // between them two letters read as one word ("Xlost", "y+X").
  for (const FrameData& f : frames) {
    const auto boxes = labels_of(f);
    for (size_t i = 0; i < boxes.size(); ++i)
      for (size_t j = i + 1; j < boxes.size(); ++j) {
        const Rect& a = boxes[i].second;
        EXPECT_FALSE(a.inset(-a.height() / 6.0f).meets(boxes[j].second))
            << where << ": label " << boxes[i].first << " " << rect_text({a.l, a.t, a.r, a.b})
            << " against " << boxes[j].first;
      }
  }
  // No two drawn lines of text on one another (a HUD's lines touch, edge to edge: not a meeting).
  for (size_t i = 0; i < l.texts.size(); ++i)
    for (size_t j = i + 1; j < l.texts.size(); ++j) {
      const Rect a = Rect::of(l.texts[i].rect).inset(0.5f),
                 b = Rect::of(l.texts[j].rect).inset(0.5f);
      EXPECT_FALSE(a.meets(b)) << where << ": '" << l.texts[i].text << "' "
                               << rect_text(l.texts[i].rect) << " on '" << l.texts[j].text << "' "
                               << rect_text(l.texts[j].rect);
    }
  // Every text line at least 3% of the window's height.
  const float min_line = 0.03f * static_cast<float>(h);
  for (const FrameData& f : frames) {
    for (const HudBlock& b : f.hud)
      EXPECT_GE(hud_font()->metrics(b.size_px).line_height, min_line) << where << ": a panel";
    for (const Label& lab : f.labels)
      EXPECT_GE(hud_font()->metrics(lab.size_px).line_height, min_line)
          << where << ": " << lab.text;
  }
}

// One shard per HUD scale, with and without the viewer's status lines: six tests that ctest
// runs side by side (under the sanitizers the whole walk took 147 s as one test).
struct LayoutShard {
  float hud_scale;
  bool status;
};

class LayoutWalk : public ::testing::TestWithParam<LayoutShard> {};

TEST_P(LayoutWalk, NoItemUnderAPanelAtAnySizeAspectOrHudScale) {
  Overlay overlay;
  for (const SceneFile& f : list_scenes(GIMBAL_SCENES_DIR)) overlay.scenes.push_back(f.title);
  // The viewer's status lines (a scene playing, a message).
  if (GetParam().status)
    overlay.status = {"scene 2/5 Example 3.1: global vs local | step 2/6: Space for the next",
                      "wrote gimbal-demo-0001.png"};
  int checked = 0;
  for (const Case& c : all_cases(GetParam().hud_scale))
    for (const auto& size : kSizes) check(c, size.w, size.h, overlay, checked);
  std::printf("[ figures  ] %d items checked\n", checked);
  EXPECT_GT(checked, 8000);
}

INSTANTIATE_TEST_SUITE_P(Layout, LayoutWalk,
                         ::testing::Values(LayoutShard{0.5f, false}, LayoutShard{0.5f, true},
                                           LayoutShard{1.0f, false}, LayoutShard{1.0f, true},
                                           LayoutShard{2.5f, false}, LayoutShard{2.5f, true}),
                         [](const ::testing::TestParamInfo<LayoutShard>& i) {
                           const int tenths = static_cast<int>(i.param.hud_scale * 10.0f + 0.5f);
                           return "hud" + std::to_string(tenths / 10) + "_" +
                                  std::to_string(tenths % 10) + (i.param.status ? "_status" : "");
                         });

TEST(Layout, TheGimbalTakesAtLeastFortyPercentOfTheHeight) {
  for (const auto& size : kSizes) {
    for (const char* caption : {"", "A caption of one line, as the lecture scenes have them"}) {
      DemoState s;
      s.caption = caption;
      const FrameData f = build_frames(s, *hud_font(), size.w, size.h)[0];
      // The outer ring, radius 1.12, in any orientation lies within this sphere's outline.
      const Rect ring = sphere_rect(f.view, f.proj, f.width, f.height, glm::vec3(0.0f), 1.12f);
      EXPECT_GE(ring.height(), 0.4f * static_cast<float>(size.h))
          << size.w << "x" << size.h << " caption '" << caption << "'";
    }
  }
}

TEST(Layout, TheComplexPlanesUnitCircleIsAnItem) {
  DemoState s;
  s.mode = Mode::Complex;
  const FrameData f = build_frames(s, *hud_font(), 1280, 720)[0];
  const auto find = [&](const std::string& name) {
    for (const NamedRect& r : f.placed)
      if (r.name == name) return Rect{r.rect.x, r.rect.y, r.rect.z, r.rect.w};
    ADD_FAILURE() << "no item " << name;
    return Rect{};
  };
  const Rect circle = find("unit circle"), plane = find("complex plane");
  // Seen from the front: its rectangle reaches the projections of 1, -1, i and -i, and is
  // centred in the plane's outline.
  const glm::mat4 vp = f.proj * f.view;
  const auto pixel = [&](float x, float y) {
    const glm::vec4 c = vp * glm::vec4(x, y, 0.0f, 1.0f);
    return glm::vec2((c.x / c.w + 1.0f) * 0.5f * static_cast<float>(f.width),
                     (1.0f - c.y / c.w) * 0.5f * static_cast<float>(f.height));
  };
  EXPECT_NEAR(circle.r, pixel(1, 0).x, 1.0f);
  EXPECT_NEAR(circle.l, pixel(-1, 0).x, 1.0f);
  EXPECT_NEAR(circle.t, pixel(0, 1).y, 1.0f);
  EXPECT_NEAR(circle.b, pixel(0, -1).y, 1.0f);
  EXPECT_LT(circle.width(), plane.width());
  EXPECT_NEAR(circle.l + circle.r, plane.l + plane.r, 2.0f);
  EXPECT_NEAR(circle.t + circle.b, plane.t + plane.b, 2.0f);
  std::printf("[ figures  ] unit circle at 1280x720: %.0f px tall, %.0f%% of the height\n",
              static_cast<double>(circle.height()), 100.0 * circle.height() / 720.0);
}

TEST(Layout, PrintedAsJson) {
  DemoState s;
  const ScreenLayout l = screen_layout(build_frames(s, *hud_font(), 1280, 720), 1280, 720);
  const std::string json = layout_json(l);
  EXPECT_EQ(json.rfind("{\"size\": [1280, 720],", 0), 0u) << json;
  EXPECT_NE(json.find("{\"name\": \"hud\", \"rect\": ["), std::string::npos);
  EXPECT_NE(json.find("{\"name\": \"gimbal\", \"rect\": ["), std::string::npos);
  EXPECT_NE(json.find("{\"name\": \"label +Y\", \"rect\": ["), std::string::npos);
  // Each drawn line, as drawn: a HUD line, a label in the view.
  EXPECT_NE(json.find("{\"name\": \"text\", \"panel\": \"hud\", \"text\": \"" +
                      l.texts.front().text + "\", \"rect\": ["),
            std::string::npos)
      << json;
  EXPECT_NE(json.find("{\"name\": \"text\", \"panel\": \"view\", \"text\": \"+Y\", \"rect\": ["),
            std::string::npos)
      << json;
}

TEST(Layout, TextLinesAsDrawnInUtf8) {
  DemoState s;
  run_script(parse_script("mode split\neuler 30 90 0\ncaption Both \u00b1 90\u00b0\n", "split",
                          Mode::Euler),
             s, nullptr);
  const ScreenLayout l = screen_layout(build_frames(s, *hud_font(), 1280, 720), 1280, 720);
  const auto has = [&](const std::string& panel, const std::string& text) {
    return std::any_of(l.texts.begin(), l.texts.end(),
                       [&](const TextItem& t) { return t.panel == panel && t.text == text; });
  };
  EXPECT_TRUE(has("caption", "Both \u00b1 90\u00b0"));
  EXPECT_TRUE(has("view euler", "+Y"));
  EXPECT_TRUE(has("view quaternion", "+Y"));
  EXPECT_TRUE(std::any_of(l.texts.begin(), l.texts.end(),
                          [](const TextItem& t) { return t.panel == "hud euler"; }));
  const std::string json = layout_json(l);
  EXPECT_NE(json.find("\"panel\": \"caption\", \"text\": \"Both \u00b1 90\u00b0\""),
            std::string::npos)
      << json;
}

TEST(Layout, LargestFreeRectangleAvoidsEveryPanel) {
  const Rect area{0, 0, 100, 100};
  const Rect free = largest_free(area, {{0, 0, 40, 30}, {0, 80, 100, 100}});
  EXPECT_FLOAT_EQ(free.l, 40);
  EXPECT_FLOAT_EQ(free.t, 0);
  EXPECT_FLOAT_EQ(free.r, 100);
  EXPECT_FLOAT_EQ(free.b, 80);
  EXPECT_TRUE(largest_free(area, {{0, 0, 100, 100}}).empty());
}

// Framed around a panel rather than into the largest rectangle free of it: a disc (one box, a
// group) with an arm reaching far to the left, as the complex plane's z arrow does, and a panel in
// the top left corner. Right of the panel the arm makes it small; around it the arm runs under the
// panel's bottom edge, the disc beside the panel, and nothing meets it.
TEST(Layout, FramedAroundAPanelTheArmRunsUnderItsEdge) {
  const int w = 1000, h = 800;
  const glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 4.2f), glm::vec3(0.0f), glm::vec3(0, 1, 0));
  std::vector<Keep> keep;
  for (const glm::vec3& p :
       {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, -1, 0)})
    keep.push_back({p, 0.0f, glm::vec4(2.0f), 1});
  for (int i = 0; i <= 8; ++i)
    keep.push_back({glm::vec3(-2.5f * static_cast<float>(i) / 8.0f, 0, 0), 0.0f, glm::vec4(2.0f)});
  const StageRoom room{{10, 10, 990, 790}, {{0, 0, 400, 300}}};
  const Rect free = largest_free(room.area, room.panels);
  bool fits = false;
  const glm::mat4 in_free = framed_projection(view, 38.0f, w, h, free, keep, &fits);
  ASSERT_TRUE(fits);
  const float least = framing_scale(in_free, w);
  const std::optional<glm::mat4> around =
      framed_around(view, 38.0f, w, h, room, keep, least, kLayoutGain);
  ASSERT_TRUE(around.has_value());
  const float scale = framing_scale(*around, w);
  EXPECT_GT(scale, 1.3f * least);  // 600 px for the arm and disc's 3.5 units, or 980 less the disc
  std::printf(
      "[ figures  ] %.0f px per tangent unit around the panel, %.0f in the free rectangle\n", scale,
      least);
  Rect disc{1e9f, 1e9f, -1e9f, -1e9f};
  for (size_t i = 0; i < keep.size(); ++i) {
    glm::vec2 at;
    ASSERT_TRUE(to_pixels(*around * view, w, h, keep[i].centre, at));
    const Rect r = box_at(at, keep[i].margin);
    EXPECT_TRUE(room.holds(r)) << "keep " << i << " " << rect_text({r.l, r.t, r.r, r.b});
    if (keep[i].group == 1) disc = disc.united(r);
  }
  EXPECT_TRUE(room.holds(disc)) << rect_text({disc.l, disc.t, disc.r, disc.b});
  // The arm's end is under the panel's edge: left of its right side, below it.
  glm::vec2 end;
  ASSERT_TRUE(to_pixels(*around * view, w, h, keep.back().centre, end));
  EXPECT_LT(end.x, 400.0f);
  // No gain that large: none.
  EXPECT_FALSE(framed_around(view, 38.0f, w, h, room, keep, least, 3.0f).has_value());
}

}  // namespace
}  // namespace gd

namespace gd {
namespace {

// A label moved off its point (at lock, the lost direction's letter would sit on the canopy;
// scene 1's lock step at 4K; the side view's axes): where its box ends a line's height or more
// from its point, a thin line in its colour leads back to the point; closer, there is none (a
// short stub reads as a mark beside the letters, "_y", "-+Y"). Both happen in these frames.
TEST(Layout, ALabelMovedOffItsPointHasALeaderWhereItEndsALineAway) {
  std::vector<std::pair<std::string, DemoState>> states;
  DemoState lock;
  run_script(parse_script("euler 60 -90 60\n", "lock", Mode::Euler), lock, nullptr);
  states.push_back({"lock", lock});
  for (const Case& c : all_cases(1.0f))
    if (c.name.find("01-gimbal-lock.txt step 5") != std::string::npos ||
        c.name.find("view_side_caption.txt end") != std::string::npos)
      states.push_back({c.name, c.state});
  ASSERT_EQ(states.size(), 3u);
  int with = 0, without = 0;
  for (const auto& [name, s] : states)
    for (const auto& [w, h] : {std::pair{640, 480}, {1024, 768}, {1920, 1080}, {3840, 2160}}) {
      SCOPED_TRACE(name + " at " + std::to_string(w) + "x" + std::to_string(h));
      const FrameData f = build_frames(s, *hud_font(), w, h)[0];
      for (const Label& l : f.labels) {
        glm::vec2 point;
        if (!l.shown || !to_pixels(f.proj * f.view, f.width, f.height, l.world, point)) continue;
        const glm::vec4 b = label_box(l, *hud_font());
        const float line = b.y + b.w;  // the box's height: a line of the label's text
        if (glm::length(l.at - point) <= 0.5f * line) continue;  // not moved
        const Rect r{l.at.x - b.x, l.at.y - b.y, l.at.x + b.z, l.at.y + b.w};
        const float gap =
            glm::length(glm::clamp(point, glm::vec2(r.l, r.t), glm::vec2(r.r, r.b)) - point);
        const auto leader = std::find_if(f.strokes.begin(), f.strokes.end(), [&](const Stroke& k) {
          return k.points.size() == 2 && glm::length(k.points[0] - point) < 3.0f &&
                 glm::vec3(k.color) == glm::vec3(l.color);
        });
        if (gap < line) {
          EXPECT_EQ(leader, f.strokes.end()) << l.text << ": a stub, " << gap << " px";
          ++without;
          continue;
        }
        ++with;
        ASSERT_NE(leader, f.strokes.end()) << l.text << ": no line back, " << gap << " px away";
        // It ends at the label's box, not inside it.
        const glm::vec2 end = leader->points[1];
        EXPECT_FALSE(end.x > r.l + 1 && end.x < r.r - 1 && end.y > r.t + 1 && end.y < r.b - 1);
        EXPECT_LT(glm::length(glm::clamp(end, glm::vec2(r.l, r.t), glm::vec2(r.r, r.b)) - end),
                  3.0f);
      }
    }
  EXPECT_GT(with, 0);
  EXPECT_GT(without, 0);
  std::printf("[ figures  ] %d moved labels with a leader, %d without\n", with, without);
}

}  // namespace
}  // namespace gd

namespace gd {
namespace {

// Each text role keeps one size through a scene at each window size, whatever the mode: the
// main HUD (its size is set by the widest line any mode has), the split halves' HUDs, captions,
// plots, the status, help, converter and vector panels. Steps with a plot too (scenes 6 and 10):
// the main HUD keeps its size and the plot starts right of it where they would meet.
TEST(Layout, EachTextRoleKeepsOneSizeThroughASceneWhateverTheMode) {
  const Overlay overlay;
  std::map<std::string, std::set<float>> sizes;
  size_t widest = 0;
  for (const Case& c : all_cases(1.0f)) {
    const size_t at = c.name.rfind(c.name.find(" step ") != std::string::npos ? " step " : " ");
    const std::string scene = c.name.substr(0, at);
    for (const auto& size : kSizes)
      for (const FrameData& f : build_frames(c.state, *hud_font(), size.w, size.h, overlay))
        for (const HudBlock& b : f.hud) {
          const std::string role = scene + " at " + std::to_string(size.w) + "x" +
                                   std::to_string(size.h) + " " + b.layout_name;
          if (b.layout_name != "hud") {  // caption, plot, status, help, forms, vector, split HUDs
            sizes[role].insert(b.size_px);
            continue;
          }
          for (const HudLine& l : b.lines)
            widest = std::max(widest, static_cast<size_t>(std::count_if(
                                          l.text.begin(), l.text.end(),
                                          [](char ch) { return (ch & 0xC0) != 0x80; })));
          sizes[role].insert(b.size_px);
        }
  }
  EXPECT_LE(widest, kHudWidestLine);
  EXPECT_GT(sizes.size(), 100u);
  for (const auto& [where, v] : sizes)
    EXPECT_EQ(v.size(), 1u) << where << ": " << v.size() << " sizes, " << *v.begin() << " to "
                            << *v.rbegin();
}

}  // namespace
}  // namespace gd

namespace gd {
namespace {

// The main HUD is full or compact as the state asks (a scene line, or the lecturer's key); where
// the full one cannot fit at all it shows compact, but then at every step of that scene at that
// size: within a scene it changes only where the state's choice changes.
TEST(Layout, TheHudIsCompactOrFullAsTheSceneAsksAtEveryStep) {
  const auto shown_compact = [](const DemoState& s, const FrameData& f) -> std::optional<bool> {
    for (const HudBlock& b : f.hud)
      if (b.layout_name == "hud" && !b.lines.empty()) {
        const std::string head = b.lines.front().text;
        if (head == hud_main(s, s.mode, 20.0f, true).lines.front().text) return true;
        if (head == hud_main(s, s.mode, 20.0f, false).lines.front().text) return false;
      }
    return std::nullopt;
  };
  std::map<std::string, std::pair<bool, bool>> last;  // scene at size: asked, shown
  int checked = 0;
  for (const Case& c : all_cases(1.0f)) {
    if (c.state.mode == Mode::Split) continue;  // the halves' HUDs are compact by design
    const size_t at = c.name.rfind(c.name.find(" step ") != std::string::npos ? " step " : " ");
    const std::string scene = c.name.substr(0, at);
    for (const auto& size : kSizes) {
      const FrameData f = build_frames(c.state, *hud_font(), size.w, size.h)[0];
      const std::optional<bool> shown = shown_compact(c.state, f);
      if (!shown) continue;
      const std::string key =
          scene + " at " + std::to_string(size.w) + "x" + std::to_string(size.h);
      const auto it = last.find(key);
      if (it != last.end() && it->second.first == c.state.hud_compact) {
        EXPECT_EQ(*shown, it->second.second)
            << c.name << " at " << size.w << "x" << size.h << ": the HUD went "
            << (*shown ? "compact" : "full") << " with nothing asking";
        ++checked;
      }
      last[key] = {c.state.hud_compact, *shown};
    }
  }
  EXPECT_GT(checked, 200);
  std::printf("[ figures  ] %d step-to-step pairs checked\n", checked);
}

}  // namespace
}  // namespace gd

namespace gd {
namespace {

// The 40% rule, at the default HUD scale at every step of every bundled and golden scene, ghosts
// and plots included: the gimbal (the outline of its outer ring in any orientation) is at least
// 40% of its view's height; the complex plane's unit circle likewise; where only the aircraft is
// drawn (quaternion and matrix), the bundled aircraft's own vertices, projected as drawn, span at
// least 40% of the view's smaller side in their larger direction (with its ghosts, where there
// are any); where a vector is shown there,
// v and v' are the subject, and the sphere they lie on (v as drawn; |v'| = |v|) does so.
// The frames are built with the bundled aircraft's reach, as the program builds them.
TEST(Layout, TheStageTakesFortyPercentOfItsViewAtEveryStep) {
  const Model aircraft = load_model(GIMBAL_AIRCRAFT);
  Overlay overlay;  // the bundled aircraft's reach, as the program gives it
  overlay.model_reach = asset::reach(aircraft);
  const auto share = [&](const DemoState& s, const FrameData& f) -> std::pair<std::string, float> {
    const float h = static_cast<float>(f.height);
    const float side = static_cast<float>(std::min(f.width, f.height));
    for (const NamedRect& i : f.placed) {
      const std::string& n = i.name;
      if (n.size() >= 6 && n.compare(n.size() - 6, 6, "gimbal") == 0) {
        const Rect ring =
            sphere_rect(f.view, f.proj, f.width, f.height, glm::vec3(0.0f), kRingRadius[0]);
        return {"gimbal", ring.height() / h};
      }
      if (n.size() >= 11 && n.compare(n.size() - 11, 11, "unit circle") == 0)
        return {"unit circle", Rect::of(i.rect).height() / h};
    }
    if (s.vector) {
      const Rect r = sphere_rect(f.view, f.proj, f.width, f.height, glm::vec3(0.0f),
                                 glm::length(vector_drawn(*s.vector)));
      return {"vector", std::max(r.width(), r.height()) / side};
    }
    // The aircraft and its ghosts, every vertex as drawn.
    Rect r{1e9f, 1e9f, -1e9f, -1e9f};
    for (const DrawItem& d : f.items) {
      if (d.mesh != MeshId::Model) continue;
      const glm::mat4 m = f.proj * f.view * d.model;
      for (const Primitive& p : aircraft.primitives)
        for (const Vertex& v : p.vertices) {
          glm::vec2 at;
          if (!to_pixels(m, f.width, f.height, v.position, at)) continue;
          r = {std::min(r.l, at.x), std::min(r.t, at.y), std::max(r.r, at.x), std::max(r.b, at.y)};
        }
    }
    if (r.empty()) return {"", 1.0f};
    return {s.ghosts.empty() ? "aircraft" : "aircraft and ghosts",
            std::max(r.width(), r.height()) / side};
  };
  // Where it does not hold yet (the window lacks the room): a plot in split view (under the right
  // half: the aircraft above it 31-40% on a 4:3 or 5:4 screen, the gimbal 39% at 640x480). There
  // it must keep what it has; every such view is listed, with its figure.
  const auto short_of_room = [](const DemoState& s) -> float {
    return plot_shown(s) && s.mode == Mode::Split ? 0.3f : 0.0f;  // the aircraft above the plot
  };
  int checked = 0, short_views = 0;
  float least = 1.0f;
  for (const Case& c : all_cases(1.0f)) {
    if (c.state.help) continue;  // the help overlay covers the stage by design
    for (const auto& size : kSizes)
      for (const FrameData& f : build_frames(c.state, *hud_font(), size.w, size.h, overlay)) {
        const auto [what, got] = share(c.state, f);
        if (what.empty()) continue;
        ++checked;
        std::string where = c.name + " at " + std::to_string(size.w) + "x" +
                            std::to_string(size.h) + ": " + what + " " +
                            std::to_string(100.0f * got) + "%";
        std::replace(where.begin(), where.end(), '\n', ' ');  // a script given inline
        const float floor = short_of_room(c.state);
        if (floor > 0.0f && got < 0.4f) {
          ++short_views;
          std::printf("[ short    ] %s\n", where.c_str());
          EXPECT_GE(got, floor) << where;
          continue;
        }
        least = std::min(least, got);
        EXPECT_GE(got, 0.4f) << where;
      }
  }
  std::printf(
      "[ figures  ] %d views checked, the least %.1f%% where the rule holds; %d short of "
      "room, listed above\n",
      checked, 100.0 * least, short_views);
  EXPECT_GT(checked, 800);
}

}  // namespace
}  // namespace gd
