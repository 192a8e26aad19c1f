#include "app/screen/frame_builder.h"

#include <algorithm>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

#include "app/screen/hud.h"
#include "app/screen/layout.h"
#include "app/screen/palette.h"
#include "app/screen/plot_panel.h"
#include "app/screen/scene_geometry.h"
#include "app/screen/stage.h"
#include "core/angles.h"

namespace gd {

namespace {

// The main HUD panel's widest share of its view before its text shrinks (then goes compact). A
// HUD made bigger (+) may take more, up to kHudShareMost: on a 4:3 screen the default size
// already fills 45% with the widest line, and + must still enlarge the text.
constexpr float kHudShare = 0.45f, kHudShareMost = 0.6f, kSplitHudShare = 0.62f;
constexpr float kSplitHudScale = 0.62f;
constexpr float kSidePanelShare = 0.37f;  // the converter and vector panels' widest share
// A plot in the bottom right corner, beside the stage: its share of the width right of the HUD.
constexpr float kPlotCornerShare = 0.45f;
// The smallest room, as a share of a view's shorter side, that the stage is drawn in.
constexpr float kLeastStage = 0.25f;
// The narrowest column, as a share of the window's width, the status lines are wrapped into.
constexpr float kStatusLeast = 0.3f;

TextSizes text_sizes(const DemoState& s, const FontFace& font, int height) {
  const float em = hud_em_px(height, s.hud_scale), min = min_text_em(font, height);
  const auto at_least = [&](float v) { return std::max(v, min); };
  return {at_least(em), at_least(em * 1.1f), at_least(em * 0.9f), min, at_least(em * 0.75f), min};
}

Rect rect_of(const HudBlock& b) { return Rect::of(b.rect); }

// A panel at most `max_w` x `max_h`.
auto within(float max_w, float max_h) {
  return [=](const Rect& r) { return r.width() <= max_w && r.height() <= max_h; };
}

// A block at em `size`, or where its panel does not fit so, at the largest whole-pixel size down
// to `min` at which it `fits` (at `min` whatever the room). The largest, not the first of a
// series of steps down: a bigger `size` (+) never gives smaller text.
template <typename Fits, typename Make>
HudBlock fitted(const FontFace& font, float size, float min, Fits fits, int vw, int vh, Make make) {
  const auto at = [&](float em) {
    HudBlock b = make(em);
    place_block(b, font, vw, vh);
    return b;
  };
  HudBlock b = at(size);
  if (fits(rect_of(b)) || size <= min) return b;
  // Fits at lo (or lo is min), not at hi: the whole-pixel sizes between them are tried.
  float lo = min, hi = size;
  HudBlock best = at(min);
  if (!fits(rect_of(best))) return best;
  for (;;) {
    const float first = std::floor(lo) + 1.0f, last = std::ceil(hi) - 1.0f;
    if (first > last) break;
    const float mid = std::floor(0.5f * (first + last));
    HudBlock m = at(mid);
    if (fits(rect_of(m))) {
      lo = mid;
      best = std::move(m);
    } else {
      hi = mid;
    }
  }
  return best;
}

// The main HUD panel of one view, full or compact as asked, at a size that fits its share of the
// view (its text shrinks down to the legible minimum).
HudBlock main_block(const DemoState& s, Mode shown, bool compact, const FontFace& font,
                    const TextSizes& t, int vw, int vh, float bottom_reserve) {
  const float share = s.mode == Mode::Split
                          ? kSplitHudShare
                          : std::min(kHudShareMost, kHudShare * std::max(1.0f, s.hud_scale));
  const float max_w = share * static_cast<float>(vw);
  const float max_bottom = static_cast<float>(vh) - bottom_reserve;
  float size = s.mode == Mode::Split ? std::max(t.min, t.main * kSplitHudScale) : t.main;
  if (s.mode != Mode::Split) {
    // The size at which the widest line any mode's panel has fits, whatever this one holds: the
    // text keeps its size when the mode changes (a 4:3 screen would otherwise fit each mode's
    // lines at a size of their own).
    const auto widest = [](float em) {
      HudBlock b;
      b.size_px = em;
      b.lines.push_back({std::string(kHudWidestLine, 'M')});
      return b;
    };
    size = fitted(
               font, size, t.min, [&](const Rect& r) { return r.width() <= max_w; }, vw, vh, widest)
               .size_px;
  }
  // Its bottom, not its height: the panel starts a margin below the view's top.
  const auto fits = [&](const Rect& r) { return r.width() <= max_w && r.b <= max_bottom; };
  HudBlock b = fitted(font, size, t.min, fits, vw, vh,
                      [&](float em) { return hud_main(s, shown, em, compact); });
  // Where even the smallest full panel reaches into the panels at the bottom (a plot and a
  // caption), the compact one.
  if (!compact && rect_of(b).b > max_bottom)
    return main_block(s, shown, true, font, t, vw, vh, bottom_reserve);
  return b;
}

void add_panel(FrameData& f, HudBlock b, const std::string& name) {
  f.panels.push_back({name, b.rect});
  b.layout_name = name;
  f.hud.push_back(b);
}

// The room the stage may take in a view, around the panels (kept a margin away from them and
// from the edges); its largest free rectangle is StageRoom::largest.
StageRoom stage_room(int vw, int vh, const std::vector<Rect>& panels, float margin) {
  StageRoom room{Rect{0, 0, static_cast<float>(vw), static_cast<float>(vh)}.inset(margin), {}};
  for (const Rect& p : panels) room.panels.push_back(p.inset(-margin));
  return room;
}

// The caption at its size, smaller (down to the legible minimum) while it is taller than 30% of
// the window or a group that must not break is wider than the window; only at the minimum is
// such a group broken between its words.
HudBlock caption_block(const DemoState& s, const FontFace& font, const TextSizes& t, int w, int h) {
  const float max_h = 0.3f * static_cast<float>(h);
  for (float size = t.caption;; size = std::max(t.min, size * 0.92f)) {
    const TextMetrics m = font.metrics(size);
    HudBlock b = hud_caption(s, m, caption_width(w, m));
    place_block(b, font, w, h);
    const Rect r = rect_of(b);
    const bool wide = r.width() > caption_width(w, m) + 2 * m.pad;
    if (!wide && r.height() <= max_h) return b;
    if (size <= t.min) {
      if (wide) {
        b = hud_caption(s, m, caption_width(w, m), false);
        place_block(b, font, w, h);
      }
      return b;
    }
  }
}

HudBlock help_block(const Overlay& overlay, const FontFace& font, const TextSizes& t, int w,
                    int h) {
  const float margin = font.metrics(t.min).margin;
  const float max_w = static_cast<float>(w) - 2 * margin,
              max_h = static_cast<float>(h) - 2 * margin;
  // The first form that fits at a legible size: the keys above the scenes, then two columns,
  // then two columns without the script lines; the scenes by number only as a last resort.
  HudBlock b;
  for (HelpForm form :
       {HelpForm::Stacked, HelpForm::TwoColumns, HelpForm::Short, HelpForm::Numbers}) {
    b = fitted(font, t.help, t.min, within(max_w, max_h), w, h,
               [&](float em) { return hud_help(overlay.scenes, em, form); });
    if (rect_of(b).height() <= max_h && rect_of(b).width() <= max_w) break;
  }
  b.anchor = Anchor::TopLeft;
  place_block(b, font, w, h);
  // Taller than the room inside the margins (a small window, text at the legible minimum): it
  // takes the margins above and below instead of running off the bottom.
  const float height = b.rect.w - b.rect.y;
  if (b.rect.w > static_cast<float>(h) - margin) {
    b.offset.y = std::max(-margin, std::floor(0.5f * (static_cast<float>(h) - height)) - margin);
    place_block(b, font, w, h);
  }
  return b;
}

HudBlock status_block(const Overlay& overlay, const FontFace& font, const TextSizes& t, int w,
                      int h, float left) {
  const TextMetrics m = font.metrics(t.status);
  const float room = std::max(static_cast<float>(w) - left - 2 * m.margin - 2 * m.pad,
                              kStatusLeast * static_cast<float>(w));
  HudBlock b = hud_status(overlay.status, m, room);
  place_block(b, font, w, h);
  return b;
}

// Where the converter and the vector panels stack: down the right edge from the top, up it from
// the bottom, or down the left edge (under the HUD, in its column).
enum class SideColumn { Top, Bottom, Left };

// The converter and the vector panels, right of `left` (or, in the left column, from the left
// edge): stacked down from `edge` pixels below the top, or (Bottom) up from `edge` pixels above
// the bottom, no further than `end` pixels from that side. One column at the largest common size
// that fits (down to the legible minimum); where even that is too tall (a large HUD and caption on
// a short screen), one column each.
std::vector<HudBlock> side_panels(const DemoState& s, const FontFace& font, const TextSizes& t,
                                  int w, int h, float left, float edge, SideColumn column,
                                  float end) {
  const float margin = font.metrics(t.min).margin;
  // The vector panel at the HUD's own size (scene 9's caption points at its lines: no smaller
  // than the HUD), the converter at 0.8 of it (its 14 lines beside a full HUD would leave the
  // stage little room); both follow + and -, and are made smaller below where they do not fit.
  const float largest = t.main;
  // At most a share of the width, so that the stage keeps room between them and the HUD.
  const float max_w =
      std::min(static_cast<float>(w) - left - 3 * margin, kSidePanelShare * static_cast<float>(w));
  struct Make {
    HudBlock (*make)(const DemoState&, float);
    float share;  // of the common size
  };
  std::vector<Make> makes;
  if (s.forms) makes.push_back({hud_forms, 0.8f});
  if (s.vector) makes.push_back({hud_vector, 1.0f});
  const auto made = [&](const Make& m, float size) {
    return m.make(s, std::max(t.min, size * m.share));
  };
  const auto place = [&](HudBlock b, float column_x, float at) {
    const bool from_bottom = column == SideColumn::Bottom;
    b.anchor = column == SideColumn::Left ? Anchor::TopLeft
               : from_bottom              ? Anchor::BottomRight
                                          : Anchor::TopRight;
    b.offset = {column == SideColumn::Left ? column_x : -column_x,
                from_bottom ? -(at - margin) : at};
    place_block(b, font, w, h);
    return b;
  };
  const auto height_of = [](const HudBlock& b) { return b.rect.w - b.rect.y; };
  for (float size = largest;; size = std::max(t.min, size * 0.92f)) {
    std::vector<HudBlock> out;
    float at = edge;
    bool fits = true;
    for (const Make& m : makes) {
      HudBlock b = place(made(m, size), 0.0f, at);
      if (b.lines.empty()) continue;
      fits &= b.rect.z - b.rect.x <= max_w;
      at += height_of(b) + margin;
      out.push_back(b);
    }
    if (fits && at <= end) return out;
    if (size <= t.min) break;
  }
  std::vector<HudBlock> out;
  float column_x = 0.0f;
  for (const Make& m : makes) {
    HudBlock b = fitted(font, largest, t.min, within(max_w, end - edge - margin), w, h,
                        [&](float em) { return made(m, em); });
    if (b.lines.empty()) continue;
    b = place(b, column_x, edge);
    column_x += b.rect.z - b.rect.x + margin;
    out.push_back(b);
  }
  return out;
}

}  // namespace

FrameData build_frame(const DemoState& s, const FontFace& font, int width, int height) {
  return build_frames(s, font, width, height)[0];
}

namespace {

// One view: its own HUD, the window-wide panels it shares (in its own coordinates), the stage.
// `plot`: where the plot lies among `shared`, if it does. The choice of the full or compact HUD
// leaves it out where the full HUD does not reach it: the plot goes where the HUD leaves room
// (single_view), and must not make the HUD compact on a large screen (scene 10's `hud full` step
// at 1920x1080).
FrameData build_view(const DemoState& s, float model_reach, Mode shown, const FontFace& font,
                     const TextSizes& t, int x, int width, int height,
                     const std::vector<Rect>& shared, const std::optional<Rect>& plot,
                     float bottom_reserve, const std::string& prefix) {
  FrameData f;
  f.x = x;
  f.width = width;
  f.height = height;
  const float margin = font.metrics(t.min).margin;
  // The room among `panels` and the HUD `h` (none: no HUD).
  const auto room_among = [&](std::vector<Rect> panels, const HudBlock* h) {
    if (h) panels.push_back(rect_of(*h));
    return stage_room(width, height, panels, margin);
  };
  StageRoom room = room_among(shared, nullptr);
  if (s.hud && !s.help) {
    // The full panel, unless it leaves the stage too little room and the compact one leaves more
    // (small screens, split halves): half the view's height for the gimbal, and for the aircraft
    // alone (drawn larger, framed with its axes) 0.62 of the view's shorter side, where it spans
    // about 40% of that side.
    const auto side = [](const StageRoom& r) {
      const Rect free = r.largest();
      return std::min(free.width(), free.height());
    };
    HudBlock b = main_block(s, shown, s.hud_compact, font, t, width, height, bottom_reserve);
    room = room_among(shared, &b);
    const float least = aircraft_alone(s, shown)
                            ? 0.62f * static_cast<float>(std::min(width, height))
                            : 0.5f * static_cast<float>(height);
    std::vector<Rect> weighed = shared;  // the panels the choice weighs
    if (plot && !rect_of(b).meets(*plot))
      weighed.erase(
          std::remove_if(weighed.begin(), weighed.end(), [&](const Rect& r) { return r == *plot; }),
          weighed.end());
    if (!s.hud_compact && side(room_among(weighed, &b)) < least) {
      const HudBlock c = main_block(s, shown, true, font, t, width, height, bottom_reserve);
      if (side(room_among(weighed, &c)) > side(room_among(weighed, &b))) {
        b = c;
        room = room_among(shared, &c);
      }
    }
    add_panel(f, b, prefix.empty() ? "hud" : "hud " + std::string(mode_name(shown)));
  }
  // Where the panels leave the stage next to no room (the help overlay on a narrow screen, at a
  // large HUD size), the view shows no stage rather than one under a panel.
  const Rect free = room.largest();
  if (std::min(free.width(), free.height()) >=
      kLeastStage * static_cast<float>(std::min(width, height)))
    add_stage(f, s, shown, font, t.label, t.min, room, prefix, model_reach);
  return f;
}

// The plot: a strip across the window above the caption; the views keep the room above.
// Returns the room the bottom panels now take.
// `left` > 0: the strip starts there (right of a HUD too tall to end above it).
// `right` >= 0: the strip ends there (under a HUD, in its column).
float add_plot(FrameData& over, const DemoState& s, const FontFace& font, const TextSizes& t,
               int width, int height, float bottom_reserve, float left = 0.0f, float right = -1.0f,
               const PlotShares& shares = kPlotStrip) {
  if (!plot_shown(s)) return bottom_reserve;
  const float margin = font.metrics(t.min).margin;
  const int frame_w = right < 0.0f ? width : static_cast<int>(right + margin);
  // Its text grows with the HUD's only to half again the legible minimum: the stage keeps room.
  PlotPanel p =
      plot_panel(s, font, std::min(t.help, 1.5f * t.min), t.min, frame_w - static_cast<int>(left),
                 height, margin, static_cast<float>(height) - bottom_reserve, shares);
  if (left > 0.0f) {
    const glm::vec4 dx(left, 0.0f, left, 0.0f);
    p.rect += dx;
    for (Fill& f : p.fills) f.rect += dx;
    for (Stroke& k : p.strokes)
      for (glm::vec2& q : k.points) q.x += left;
    for (HudBlock& b : p.text) b.rect += dx;
  }
  over.panels.push_back({"plot", p.rect});
  over.fills.insert(over.fills.end(), p.fills.begin(), p.fills.end());
  over.strokes.insert(over.strokes.end(), p.strokes.begin(), p.strokes.end());
  for (HudBlock b : p.text) {
    b.layout_name = "plot";
    over.hud.push_back(b);
  }
  return static_cast<float>(height) - p.rect.y + margin;
}

// The panel `name` of `in`, if it has one.
std::optional<Rect> panel_rect(const FrameData& in, const std::string& name) {
  for (const NamedRect& p : in.panels)
    if (p.name == name) return Rect::of(p.rect);
  return std::nullopt;
}

// The text size the panel `name` of `over` was given (0: none).
float panel_em(const FrameData& over, const std::string& name) {
  for (const HudBlock& b : over.hud)
    if (b.layout_name == name) return b.size_px;
  return 0.0f;
}

// What every frame shares: the text sizes, and the window-wide panels placed first (caption,
// help), which the views are framed around.
struct Window {
  const DemoState& s;
  const FontFace& font;
  const Overlay& overlay;
  int width, height;
  TextSizes t;
  float margin;
  float bottom_reserve;   // the bottom panels' band: the caption's and a plot's
  float caption_reserve;  // the caption's band alone: the single view's HUD ends above it
  FrameData over;         // the window-wide panels

  std::vector<Rect> shared(float dx) const {
    std::vector<Rect> r;
    for (const NamedRect& p : over.panels) r.push_back(Rect::of(p.rect).moved(-dx, 0.0f));
    return r;
  }
  // The plot taken out of the window's panels and laid out again from `left` to `right` (as
  // add_plot takes them), its bottom above the caption. Returns its panel, if it shows; the
  // bottom reserve stays the strip's.
  // `reserve`: the band below it (< 0: the caption's).
  std::optional<Rect> replot(float left, float right, const PlotShares& shares = kPlotStrip,
                             float reserve = -1.0f) {
    take_out("plot");
    over.fills.clear();  // the plot's own: no other window-wide panel has fills or strokes
    over.strokes.clear();
    add_plot(over, s, font, t, width, height, reserve < 0.0f ? caption_reserve : reserve, left,
             right, shares);
    return panel_rect(over, "plot");
  }
  // The window-wide panel `name` and its text taken out.
  void take_out(const std::string& name) {
    over.panels.erase(std::remove_if(over.panels.begin(), over.panels.end(),
                                     [&](const NamedRect& p) { return p.name == name; }),
                      over.panels.end());
    over.hud.erase(std::remove_if(over.hud.begin(), over.hud.end(),
                                  [&](const HudBlock& b) { return b.layout_name == name; }),
                   over.hud.end());
  }
  // The caption at the size it has, centred in the column from the left edge to `right`
  // instead of across the window. Returns its panel; none (and the caption stays) where that
  // would break a group, or make it taller than the window's caption may be.
  std::optional<Rect> caption_in(int right) {
    const float em = panel_em(over, "caption");
    if (em <= 0.0f) return std::nullopt;
    const TextMetrics m = font.metrics(em);
    HudBlock c = hud_caption(s, m, caption_width(right, m));
    place_block(c, font, right, height);
    const Rect r = rect_of(c);
    if (r.width() > caption_width(right, m) + 2 * m.pad || r.height() > 0.3f * height)
      return std::nullopt;
    take_out("caption");
    add_panel(over, c, "caption");
    return r;
  }
  // From the top down to the caption's band, or (split) from above it up to the top.
  void add_side_panels(float left, float edge, SideColumn column) {
    const float end =
        static_cast<float>(height) - (column == SideColumn::Bottom ? 0.0f : bottom_reserve);
    for (const HudBlock& b : side_panels(s, font, t, width, height, left, edge, column, end))
      add_panel(over, b, b.lines.front().text.rfind("FOUR", 0) == 0 ? "forms" : "vector");
  }
};

Window window_panels(const DemoState& s, const FontFace& font, const Overlay& overlay, int width,
                     int height) {
  Window w{s, font, overlay, width, height, text_sizes(s, font, height), 0.0f, 0.0f, 0.0f, {}};
  w.margin = font.metrics(w.t.min).margin;
  w.over.width = width;
  w.over.height = height;
  w.over.clear_first = false;
  w.bottom_reserve = 2 * w.margin;
  // The help is modal: while it shows, it takes the caption's place too.
  if (s.hud && caption_shown(s) && !s.help) {
    const HudBlock c = caption_block(s, font, w.t, width, height);
    w.bottom_reserve = static_cast<float>(height) - c.rect.y + w.margin;
    add_panel(w.over, c, "caption");
  }
  if (s.help) add_panel(w.over, help_block(overlay, font, w.t, width, height), "help");
  w.caption_reserve = w.bottom_reserve;
  w.bottom_reserve = add_plot(w.over, s, font, w.t, width, height, w.bottom_reserve);
  return w;
}

// Whether `r` meets a panel of the view or of the window, or leaves the window.
bool meets_panel(const Window& w, const FrameData& f, const Rect& r) {
  const Rect window{0, 0, static_cast<float>(w.width), static_cast<float>(w.height)};
  if (!r.inside(window)) return true;
  for (const auto* list : {&f.panels, &w.over.panels})
    for (const NamedRect& p : *list)
      if (r.meets(Rect::of(p.rect))) return true;
  return false;
}

// Whether the plot's text lines, as drawn, all lie inside its panel and none on another (in a
// narrow panel the axis's labels can meet).
bool plot_readable(const FrameData& over, const Rect& plot, const FontFace& font) {
  FrameData lines;
  for (const HudBlock& b : over.hud)
    if (b.layout_name == "plot") lines.hud.push_back(b);
  add_text_items(lines, font, "view");
  const std::vector<TextItem>& t = lines.texts;
  for (size_t i = 0; i < t.size(); ++i) {
    const Rect a = Rect::of(t[i].rect).inset(0.5f);
    if (!a.inside(plot)) return false;
    for (size_t j = i + 1; j < t.size(); ++j)
      if (a.meets(Rect::of(t[j].rect).inset(0.5f))) return false;
  }
  return true;
}

// How large the view draws its stage: the height in pixels of a unit sphere at the origin (0
// where it draws none).
float stage_scale(const FrameData& f) {
  if (f.placed.empty()) return 0.0f;
  return sphere_rect(f.view, f.proj, f.width, f.height, glm::vec3(0.0f), 1.0f).height();
}

// The converter panel under the HUD, in its column, instead of down the right edge, where the
// view (placed again around it, with the same HUD and the panel at the same size) then draws its
// stage larger: on a 5:4 or 4:3 screen the HUD and the panel side by side leave the stage only
// the strip between or below them (the full HUD at 1280x1024: the gimbal 34% of the height). The
// vector panel stays right, where scene 9's caption points ("panel, right").
template <typename View>
void under_hud(Window& w, FrameData& f, const FrameData& without, const View& view) {
  if (w.s.help || w.s.vector || !w.s.forms) return;
  const std::optional<Rect> hud = panel_rect(f, "hud");
  if (!hud) return;
  const Rect h = *hud;
  float below = h.b;  // and below a status line put under the HUD
  for (const NamedRect& p : without.panels)
    if (p.name == "status" && p.rect.x < h.r) below = std::max(below, p.rect.w);
  const FrameData beside = w.over;
  w.over = without;
  w.add_side_panels(0.0f, below, SideColumn::Left);
  const Rect window{0, 0, static_cast<float>(w.width), static_cast<float>(w.height)};
  // As large as down the right edge, or at least as large as the HUD's own text.
  const float least = std::min(panel_em(beside, "forms"), panel_em(f, "hud"));
  bool clear = w.over.panels.size() > without.panels.size() && panel_em(w.over, "forms") >= least;
  for (size_t i = without.panels.size(); i < w.over.panels.size(); ++i) {
    const Rect r = Rect::of(w.over.panels[i].rect);
    clear &= r.inside(window.inset(w.margin - 1.0f)) && !r.meets(h);
    for (size_t j = 0; j < i; ++j) clear &= !r.meets(Rect::of(w.over.panels[j].rect));
  }
  if (clear) {
    FrameData g = view();
    if (panel_rect(g, "hud") == hud && stage_scale(g) > kLayoutGain * stage_scale(f)) {
      f = std::move(g);
      return;
    }
  }
  w.over = beside;
}

// The caption under the HUD, in its column (at its size, centred there), and the plot in the
// corner right of the HUD down to the window's bottom, where the view (placed again, with the
// same HUD) then draws its stage larger: on a 4:3 or 5:4 screen the full HUD, the plot and the
// caption's band across the window left the stage only the strip above the plot (the gimbal
// 34-36% of the height). Not with the side panels, which go down the right edge.
template <typename View>
void caption_under_hud(Window& w, FrameData& f, const View& view) {
  if (w.s.help || w.s.forms || w.s.vector || !w.overlay.status.empty()) return;
  const std::optional<Rect> hud = panel_rect(f, "hud"), plot = panel_rect(w.over, "plot");
  if (!hud || !plot) return;
  const FrameData before = w.over;
  const std::optional<Rect> r = w.caption_in(static_cast<int>(hud->r + w.margin));
  if (!r || r->t < hud->b + w.margin) {
    w.over = before;
    return;
  }
  const float plot_em = panel_em(before, "plot");
  const std::optional<Rect> corner = w.replot(hud->r, -1.0f, kPlotStrip, 2 * w.margin);
  if (corner && panel_em(w.over, "plot") == plot_em && !corner->meets(*r) &&
      plot_readable(w.over, *corner, w.font)) {
    FrameData g = view();
    const std::optional<Rect> h = panel_rect(g, "hud");
    if (h && h->width() == hud->width() && h->height() == hud->height() &&
        stage_scale(g) > kLayoutGain * stage_scale(f)) {
      f = std::move(g);
      return;
    }
  }
  w.over = before;
}

// One view: the status line and the side panels go right of the HUD (or the help; the forms
// panel may go under the HUD: under_hud), so the view
// (and its HUD) is placed first without them. A status line that meets nothing placed leaves the
// stage where it was (a message appearing must not move the aircraft); otherwise, and for the
// side panels, the view is placed again around them.
FrameData single_view(Window& w) {
  // The view around the window's panels as they are at the call.
  const auto view = [&] {
    return build_view(w.s, w.overlay.model_reach, w.s.mode, w.font, w.t, 0, w.width, w.height,
                      w.shared(0), panel_rect(w.over, "plot"), w.caption_reserve, "");
  };
  // The HUD keeps its size when a plot appears (one text size through a scene): it is fitted
  // above the caption alone, and the plot goes where it leaves room (below).
  FrameData f = view();
  const auto plot_em = [&] {
    for (const HudBlock& b : w.over.hud)
      if (b.layout_name == "plot") return b.size_px;
    return 0.0f;
  };
  const std::optional<Rect> first = panel_rect(w.over, "plot");
  if (const std::optional<Rect> hud = panel_rect(f, "hud"); hud && first) {
    // Under the HUD, in its column, where it fits there at its text size: the stage then keeps
    // the view's whole height beside the HUD, and the chart is as tall as beside the stage where
    // that fits too. The view is placed again around it; should that pick the other (full or
    // compact) HUD and meet the plot, the plot goes back across.
    const float em = plot_em();
    const FrameData across = w.over;  // the window's panels with the plot across the window
    std::optional<Rect> under = w.replot(0.0f, hud->r, kPlotBeside);
    if (!under || under->t < hud->b + w.margin || plot_em() != em) under = w.replot(0.0f, hud->r);
    bool placed = false;
    if (under && under->t >= hud->b + w.margin && plot_em() == em) {
      FrameData g = view();
      const std::optional<Rect> h = panel_rect(g, "hud");
      if (h && !h->meets(*under)) {
        f = std::move(g);
        placed = true;
      }
    }
    if (!placed) {
      w.over = across;
      // Across the window below the HUD and the stage; or, where the HUD reaches into it, right
      // of the HUD. Twice at most: the view placed again may choose the other HUD, which can
      // reach the moved plot too.
      for (int pass = 0; pass < 2; ++pass) {
        const std::optional<Rect> h = panel_rect(f, "hud"), plot = panel_rect(w.over, "plot");
        if (!h || !plot || !h->meets(*plot)) break;
        w.replot(h->r, -1.0f);
        f = view();
      }
    }
    // In a bottom corner beside the stage, where that leaves the stage more room than the strip
    // does (the stage then has the height down to the caption): right of the HUD on a wide
    // window, or under a short HUD and wider than it.
    const float right_of_hud = static_cast<float>(w.width) - hud->r;
    const float em_now = plot_em();
    const FrameData strip = w.over;
    FrameData best = w.over;
    for (const auto& [left, right] :
         {std::pair{hud->r + (1.0f - kPlotCornerShare) * right_of_hud, -1.0f},
          std::pair{0.0f, kPlotCornerShare * static_cast<float>(w.width)}}) {
      w.over = strip;
      const std::optional<Rect> corner = w.replot(left, right, kPlotBeside);
      if (!corner || plot_em() != em_now || !plot_readable(w.over, *corner, w.font)) continue;
      FrameData g = view();
      // The same HUD (full or compact) as with the plot under it: only the plot moves.
      const std::optional<Rect> h = panel_rect(g, "hud"), before = panel_rect(f, "hud");
      if (h && before && h->height() == before->height() && !h->meets(*corner) &&
          stage_scale(g) > kLayoutGain * stage_scale(f)) {
        f = std::move(g);
        best = w.over;
      }
    }
    w.over = best;
    caption_under_hud(w, f, view);
  }
  if (!w.overlay.status.empty() || w.s.forms || w.s.vector) {
    float left = 0.0f;
    for (const NamedRect& p : f.panels) left = std::max(left, p.rect.z);
    for (const NamedRect& p : w.over.panels)
      if (p.name == "help") left = std::max(left, p.rect.z);
    float top = 0.0f;
    bool reframe = w.s.forms || w.s.vector;
    if (!w.overlay.status.empty()) {
      // Right of the HUD (or the help); where that leaves too narrow a column, below it; where
      // that meets a panel too, the status waits until there is room (the help closes, -).
      HudBlock b = status_block(w.overlay, w.font, w.t, w.width, w.height, left);
      if (meets_panel(w, f, rect_of(b))) {
        b = status_block(w.overlay, w.font, w.t, w.width, w.height, 0.0f);
        b.anchor = Anchor::TopLeft;
        for (const auto* list : {&f.panels, &w.over.panels})
          for (const NamedRect& p : *list)
            if (p.name == "hud" || p.name == "help") b.offset.y = std::max(b.offset.y, p.rect.w);
        place_block(b, w.font, w.width, w.height);
      }
      if (!meets_panel(w, f, rect_of(b))) {
        add_panel(w.over, b, "status");
        const Rect status = Rect::of(w.over.panels.back().rect).inset(-w.margin);
        if (b.anchor == Anchor::TopRight) top = w.over.panels.back().rect.w;
        for (const NamedRect& p : f.placed) reframe |= status.meets(Rect::of(p.rect));
      }
    }
    const FrameData without = w.over;  // the window's panels before the side panels
    w.add_side_panels(left, top, SideColumn::Top);
    if (reframe) f = view();
    under_hud(w, f, without, view);
  }
  for (const HudBlock& b : w.over.hud) f.hud.push_back(b);
  for (const NamedRect& p : w.over.panels) f.panels.push_back(p);
  f.fills = std::move(w.over.fills);  // the plot's (the view draws none of its own)
  // The plot's strokes after the view's own (the lines leading to moved labels).
  f.strokes.insert(f.strokes.end(), w.over.strokes.begin(), w.over.strokes.end());
  add_text_items(f, w.font, "view");
  return f;
}

// Split: a dark background shows as a two-pixel divider between the halves; the plot, the status
// and the side panels go at the bottom of the right half, above the caption (the top belongs to
// the halves' HUDs). The right half draws the aircraft alone, which needs the least room; the
// gimbal keeps its half's height down to the caption (a plot across both halves left it 17-38%
// of the height).
// `caption_left`: the caption under the left half alone, and the plot down to the window's bottom
// (none where the caption does not fit there at its size).
std::vector<FrameData> split_layout(Window& w, bool caption_left) {
  const float half = 0.5f * static_cast<float>(w.width);
  const int left_w = std::max(1, w.width / 2 - 1);
  const int right_x = std::min(w.width - 1, w.width / 2 + 1);
  if (caption_left && !w.caption_in(left_w)) return {};
  if (const std::optional<Rect> plot = w.replot(static_cast<float>(right_x), -1.0f, kPlotHalf,
                                                caption_left ? 2 * w.margin : w.caption_reserve))
    w.bottom_reserve = static_cast<float>(w.height) - plot->t + w.margin;
  if (!w.overlay.status.empty()) {
    HudBlock b = status_block(w.overlay, w.font, w.t, w.width, w.height, half);
    b.anchor = Anchor::BottomLeft;
    b.offset.y = -(w.bottom_reserve - 2 * w.margin);
    place_block(b, w.font, w.width, w.height);
    add_panel(w.over, b, "status");
  }
  w.add_side_panels(half, w.bottom_reserve - w.margin, SideColumn::Bottom);
  std::vector<FrameData> frames(1);
  frames[0].width = w.width;
  frames[0].height = w.height;
  frames[0].clear = {0.04f, 0.04f, 0.05f, 1.0f};
  const struct {
    Mode mode;
    int x, w;
  } halves[] = {{Mode::Euler, 0, left_w}, {Mode::Quaternion, right_x, w.width - right_x}};
  for (const auto& h : halves) {
    const std::string name = mode_name(h.mode);
    // The half's HUD ends above the plot, status and side panels at the bottom of its column.
    float reserve = w.caption_reserve;
    for (const NamedRect& p : w.over.panels)
      if (p.name != "caption" && p.rect.x < static_cast<float>(h.x + h.w) &&
          p.rect.z > static_cast<float>(h.x))
        reserve = std::max(reserve, static_cast<float>(w.height) - p.rect.y + w.margin);
    frames.push_back(build_view(w.s, w.overlay.model_reach, h.mode, w.font, w.t, h.x, h.w, w.height,
                                w.shared(static_cast<float>(h.x)), std::nullopt, reserve,
                                name + ": "));
    frames.back().panels.insert(
        frames.back().panels.begin(),
        {"view " + name, {0, 0, static_cast<float>(h.w), static_cast<float>(w.height)}});
    add_text_items(frames.back(), w.font, "view " + name);
  }
  add_text_items(w.over, w.font, "view");  // panels only: the window-wide ones draw no labels
  frames.push_back(std::move(w.over));
  return frames;
}

// The caption goes under the left half where that leaves the gimbal 40% of the height and the
// aircraft more room: under the right half the aircraft has the height its HUD, the plot and the
// caption leave (at 1024x768, 31-38% of the half's width for its drawn extent); the gimbal, 40% of
// the whole height, has more to spare.
std::vector<FrameData> split_views(Window& w) {
  if (!plot_shown(w.s) || !caption_shown(w.s)) return split_layout(w, false);
  Window left = w;
  std::vector<FrameData> frames = split_layout(w, false);
  if (frames.size() < 4) return frames;
  std::vector<FrameData> g = split_layout(left, true);
  if (g.size() < 4) return frames;
  const FrameData& gimbal = g[1];
  const float ring = sphere_rect(gimbal.view, gimbal.proj, gimbal.width, gimbal.height,
                                 glm::vec3(0.0f), kRingRadius[0])
                         .height();
  if (ring >= 0.4f * static_cast<float>(w.height) &&
      stage_scale(g[2]) > kLayoutGain * stage_scale(frames[2]))
    return g;
  return frames;
}

}  // namespace

std::vector<FrameData> build_frames(const DemoState& s, const FontFace& font, int width, int height,
                                    const Overlay& overlay) {
  if (s.blank) {
    FrameData black;
    black.width = width;
    black.height = height;
    black.clear = {0.0f, 0.0f, 0.0f, 1.0f};
    return {black};
  }
  Window w = window_panels(s, font, overlay, width, height);
  if (s.mode == Mode::Split) return split_views(w);
  return {single_view(w)};
}

}  // namespace gd
