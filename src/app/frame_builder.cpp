#include "app/frame_builder.h"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

#include "app/hud.h"
#include "app/layout.h"
#include "app/palette.h"
#include "app/plot_panel.h"
#include "app/scene_geometry.h"
#include "core/angles.h"

namespace gd {

namespace {

constexpr float kFovDeg = 38.0f;
// The stage is framed as the camera sees it from this distance; a camera nearer than that (the
// mouse wheel, a scripted view) shows it larger, one farther away smaller.
constexpr double kFramingDistance = 4.2;
// The main HUD panel's widest share of its view before its text shrinks (then goes compact).
constexpr float kHudShare = 0.45f, kSplitHudShare = 0.62f;
constexpr float kSplitHudScale = 0.62f;
// The smallest room, as a share of a view's shorter side, that the stage is drawn in.
constexpr float kLeastStage = 0.25f;

glm::mat4 view_matrix(const Camera& c, double distance) {
  const double yaw = deg_to_rad(c.yaw_deg), pitch = deg_to_rad(c.pitch_deg);
  const glm::vec3 eye(static_cast<float>(distance * std::sin(yaw) * std::cos(pitch)),
                      static_cast<float>(distance * std::sin(pitch)),
                      static_cast<float>(distance * std::cos(yaw) * std::cos(pitch)));
  return glm::lookAt(eye, glm::vec3(0.0f), glm::vec3(0, 1, 0));
}

// Text sizes for the window's height and the user's HUD scale, none under the legible minimum.
struct TextSizes {
  float main, caption, label, status, help, min;
};

TextSizes text_sizes(const DemoState& s, const FontFace& font, int height) {
  const float em = hud_em_px(height, s.hud_scale), min = min_text_em(font, height);
  const auto at_least = [&](float v) { return std::max(v, min); };
  return {at_least(em), at_least(em * 1.1f), at_least(em * 0.9f), min, at_least(em * 0.75f), min};
}

Rect rect_of(const HudBlock& b) { return Rect::of(b.rect); }

// A block at em `size`, made smaller (down to `min`) until its panel fits `max_w` x `max_h`.
template <typename Make>
HudBlock fitted(const FontFace& font, float size, float min, float max_w, float max_h, int vw,
                int vh, Make make) {
  for (;;) {
    HudBlock b = make(size);
    place_block(b, font, vw, vh);
    const Rect r = rect_of(b);
    if ((r.width() <= max_w && r.height() <= max_h) || size <= min) return b;
    size = std::max(min, size * 0.92f);
  }
}

// The main HUD panel of one view, full or compact as asked, at a size that fits its share of the
// view (its text shrinks down to the legible minimum).
HudBlock main_block(const DemoState& s, Mode shown, bool compact, const FontFace& font,
                    const TextSizes& t, int vw, int vh, float bottom_reserve) {
  const float share = s.mode == Mode::Split ? kSplitHudShare : kHudShare;
  const float max_w = share * static_cast<float>(vw);
  const float max_h = static_cast<float>(vh) - bottom_reserve;
  const float size = s.mode == Mode::Split ? std::max(t.min, t.main * kSplitHudScale) : t.main;
  HudBlock b = fitted(font, size, t.min, max_w, max_h, vw, vh,
                      [&](float em) { return hud_main(s, shown, em, compact); });
  // Where even the smallest full panel is taller than the room above the panels at the bottom
  // (a plot and a caption), the compact one.
  if (!compact && rect_of(b).height() > max_h)
    return main_block(s, shown, true, font, t, vw, vh, bottom_reserve);
  return b;
}

// The text box of a label around its anchor, as the renderer draws it (with its shadow).
glm::vec4 label_box(const Label& l, const FontFace& font) {
  const TextMetrics m = font.metrics(l.size_px);
  const float w = m.measure(l.text), base = 0.35f * m.em;
  return {w * 0.5f, m.ascent - base, w * 0.5f + 2.0f, m.line_height - m.ascent + base + 2.0f};
}

// What the camera must keep in the free rectangle: the stage (rings, stand, arrows and their
// letters in any orientation), the world axes' letters, and the ghosts with their labels.
std::vector<Keep> keep_list(const FrameData& f, const DemoState& s, const FontFace& font,
                            float label_em) {
  const TextMetrics m = font.metrics(label_em);
  const float margin = 0.5f * m.measure("lost") + 2.0f;
  std::vector<Keep> keep = {{glm::vec3(0.0f), kStageRadius, glm::vec4(margin, m.em, margin, m.em)}};
  for (const Label& l : f.labels)
    if (glm::length(l.world) > kStageRadius) keep.push_back({l.world, 0.0f, label_box(l, font)});
  for (const Ghost& g : s.ghosts) keep.push_back({g.at, kGhostRadius, glm::vec4(0.0f)});
  return keep;
}

// The labels' places on screen, and every item's rectangle.
void place_items(FrameData& f, const DemoState& s, Mode shown, const FontFace& font,
                 const std::string& prefix) {
  const glm::mat4 vp = f.proj * f.view;
  for (Label& l : f.labels) {
    l.shown = to_pixels(vp, f.width, f.height, l.world, l.at);
    if (!l.shown) continue;
    const glm::vec4 box = label_box(l, font);
    f.placed.push_back(
        {prefix + "label " + l.text,
         {l.at.x - box.x, l.at.y - box.y, l.at.x + box.z, l.at.y + box.w}});
  }
  const auto sphere = [&](const std::string& name, const glm::vec3& c, float r) {
    const Rect q = sphere_rect(f.view, f.proj, f.width, f.height, c, r);
    f.placed.push_back({prefix + name, {q.l, q.t, q.r, q.b}});
  };
  sphere("aircraft", glm::vec3(0.0f), kGhostRadius);
  if (shown == Mode::Euler) {
    sphere("gimbal", glm::vec3(0.0f), kStageRadius);
    const LockInfo lock = lock_info(s.order, s.angles);
    if (lock.near) {
      const Rect a = sphere_rect(f.view, f.proj, f.width, f.height, lock.lost * 0.7f, 0.72f);
      const Rect b = sphere_rect(f.view, f.proj, f.width, f.height, -lock.lost * 0.7f, 0.72f);
      const Rect u = a.united(b);
      f.placed.push_back({prefix + "lost arrow", {u.l, u.t, u.r, u.b}});
    }
  } else {
    sphere("body axes", glm::vec3(0.0f), 1.0f);
  }
  for (size_t i = 0; i < s.ghosts.size(); ++i)
    sphere("ghost " + std::to_string(i + 1), s.ghosts[i].at, kGhostRadius);
}

// The 3D content of one view, showing the model `shown`, framed into `free`.
void add_scene(FrameData& f, const DemoState& s, Mode shown, const FontFace& font,
               const TextSizes& t, const Rect& free, const std::string& prefix) {
  add_world(f);
  const glm::mat3 orientation = s.orientation_in(shown);
  // Scaled from a largest extent of 1 to 1.1: a typical aircraft still clears the inner ring.
  f.items.push_back({MeshId::Model,
                     glm::mat4(orientation) * glm::scale(glm::mat4(1.0f), glm::vec3(1.1f)),
                     glm::vec4(1.0f)});
  if (shown == Mode::Euler) add_rings(f, s);
  else add_body_axes(f, orientation);
  add_ghosts(f, s);
  const bool euler = shown == Mode::Euler;
  add_trail(f, euler ? s.trail_stack : s.trail_model,
            euler ? palette::kTrailStack : palette::kTrailModel, 0.016f);
  // Each half of a split view shows the other half's path too, thinner and dimmer.
  if (s.mode == Mode::Split)
    add_trail(f, euler ? s.trail_model : s.trail_stack,
              dim(euler ? palette::kTrailModel : palette::kTrailStack, 0.7f), 0.008f);
  // Labels at their size, or at the smallest legible one where that does not fit (a long ghost
  // label at a large HUD size on a small screen).
  const glm::mat4 framing = view_matrix(s.camera, kFramingDistance);
  bool fits = false;
  for (float size : {t.label, t.min}) {
    for (Label& l : f.labels) l.size_px = size;
    f.proj = framed_projection(framing, kFovDeg, f.width, f.height, free,
                               keep_list(f, s, font, size), &fits);
    if (fits) break;
  }
  f.view = view_matrix(s.camera, s.camera.distance);
  place_items(f, s, shown, font, prefix);
}

void add_panel(FrameData& f, const HudBlock& b, const std::string& name) {
  f.panels.push_back({name, b.rect});
  f.hud.push_back(b);
}

// The room the stage may take in a view: the largest rectangle that meets no panel, kept a
// margin away from them and from the edges.
Rect free_rect(int vw, int vh, const std::vector<Rect>& panels, float margin) {
  std::vector<Rect> grown;
  for (const Rect& p : panels) grown.push_back(p.inset(-margin));
  const Rect area = Rect{0, 0, static_cast<float>(vw), static_cast<float>(vh)}.inset(margin);
  return largest_free(area, grown);
}

HudBlock caption_block(const DemoState& s, const FontFace& font, const TextSizes& t, int w, int h) {
  return fitted(font, t.caption, t.min, static_cast<float>(w), 0.3f * static_cast<float>(h), w, h,
                [&](float em) {
                  const TextMetrics m = font.metrics(em);
                  return hud_caption(s, m, caption_width(w, m));
                });
}

HudBlock help_block(const Overlay& overlay, const FontFace& font, const TextSizes& t, int w,
                    int h) {
  const float margin = font.metrics(t.min).margin;
  HudBlock b = fitted(font, t.help, t.min, static_cast<float>(w) - 2 * margin,
                      static_cast<float>(h) - 2 * margin, w, h,
                      [&](float em) { return hud_help(overlay.scenes, em); });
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
                              0.3f * static_cast<float>(w));
  HudBlock b = hud_status(overlay.status, m, room);
  place_block(b, font, w, h);
  return b;
}

}  // namespace

FrameData build_frame(const DemoState& s, const FontFace& font, int width, int height) {
  return build_frames(s, font, width, height)[0];
}

namespace {

// One view: its own HUD, the window-wide panels it shares (in its own coordinates), the stage.
FrameData build_view(const DemoState& s, Mode shown, const FontFace& font, const TextSizes& t,
                     int x, int width, int height, const std::vector<Rect>& shared,
                     float bottom_reserve, const std::string& prefix) {
  FrameData f;
  f.x = x;
  f.width = width;
  f.height = height;
  const float margin = font.metrics(t.min).margin;
  Rect free = free_rect(width, height, shared, margin);
  if (s.hud && !s.help) {
    // The full panel, unless it leaves the stage less than half the view's height and the
    // compact one leaves more (small screens, split halves).
    const auto room_with = [&](const HudBlock& b) {
      std::vector<Rect> panels = shared;
      panels.push_back(rect_of(b));
      return free_rect(width, height, panels, margin);
    };
    const auto side = [](const Rect& r) { return std::min(r.width(), r.height()); };
    HudBlock b = main_block(s, shown, s.hud_compact, font, t, width, height, bottom_reserve);
    free = room_with(b);
    if (!s.hud_compact && side(free) < 0.5f * static_cast<float>(height)) {
      const HudBlock c = main_block(s, shown, true, font, t, width, height, bottom_reserve);
      const Rect compact_free = room_with(c);
      if (side(compact_free) > side(free)) {
        b = c;
        free = compact_free;
      }
    }
    add_panel(f, b, prefix.empty() ? "hud" : "hud " + std::string(mode_name(shown)));
  }
  // Where the panels leave the stage next to no room (the help overlay on a narrow screen, at a
  // large HUD size), the view shows no stage rather than one under a panel.
  const float room = std::min(free.width(), free.height());
  if (room >= kLeastStage * static_cast<float>(std::min(width, height)))
    add_scene(f, s, shown, font, t, free, prefix);
  return f;
}

// ---- The plot: a strip across the window above the caption; the views keep the room above ----
// Returns the room the bottom panels now take.
float add_plot(FrameData& over, const DemoState& s, const FontFace& font, const TextSizes& t,
               int width, int height, float bottom_reserve) {
  if (!plot_shown(s)) return bottom_reserve;
  const float margin = font.metrics(t.min).margin;
  // Its text grows with the HUD's only to half again the legible minimum: the stage keeps room.
  const PlotPanel p = plot_panel(s, font, std::min(t.help, 1.5f * t.min), t.min, width, height,
                                 margin, static_cast<float>(height) - bottom_reserve);
  over.panels.push_back({"plot", p.rect});
  over.fills.insert(over.fills.end(), p.fills.begin(), p.fills.end());
  over.strokes.insert(over.strokes.end(), p.strokes.begin(), p.strokes.end());
  over.hud.insert(over.hud.end(), p.text.begin(), p.text.end());
  return static_cast<float>(height) - p.rect.y + margin;
}
// ---- end of the plot ----

}  // namespace

std::vector<FrameData> build_frames(const DemoState& s, const FontFace& font, int width,
                                    int height, const Overlay& overlay) {
  if (s.blank) {
    FrameData black;
    black.width = width;
    black.height = height;
    black.clear = {0.0f, 0.0f, 0.0f, 1.0f};
    return {black};
  }
  const TextSizes t = text_sizes(s, font, height);
  const float margin = font.metrics(t.min).margin;
  // Window-wide panels first: the views are framed around them.
  FrameData over;
  over.width = width;
  over.height = height;
  over.clear_first = false;
  float bottom_reserve = 2 * margin;
  // The help is modal: while it shows, it takes the caption's place too.
  if (s.hud && !s.caption.empty() && !s.help) {
    const HudBlock c = caption_block(s, font, t, width, height);
    bottom_reserve = static_cast<float>(height) - c.rect.y + margin;
    add_panel(over, c, "caption");
  }
  if (s.help) add_panel(over, help_block(overlay, font, t, width, height), "help");
  bottom_reserve = add_plot(over, s, font, t, width, height, bottom_reserve);
  std::vector<FrameData> frames;
  if (s.mode != Mode::Split) {
    std::vector<Rect> shared;
    for (const NamedRect& p : over.panels) shared.push_back(Rect::of(p.rect));
    // The status line goes right of the HUD: place the view (and its HUD) first without it.
    FrameData f = build_view(s, s.mode, font, t, 0, width, height, shared, bottom_reserve, "");
    if (!overlay.status.empty()) {
      float left = 0.0f;  // right of the HUD or the help, whichever is there
      for (const NamedRect& p : f.panels) left = std::max(left, p.rect.z);
      for (const NamedRect& p : over.panels) if (p.name == "help") left = std::max(left, p.rect.z);
      add_panel(over, status_block(overlay, font, t, width, height, left), "status");
      shared.push_back(Rect::of(over.panels.back().rect));
      f = build_view(s, s.mode, font, t, 0, width, height, shared, bottom_reserve, "");
    }
    for (const HudBlock& b : over.hud) f.hud.push_back(b);
    for (const NamedRect& p : over.panels) f.panels.push_back(p);
    f.fills = std::move(over.fills);  // the plot's (the view draws none of its own)
    f.strokes = std::move(over.strokes);
    frames.push_back(std::move(f));
    return frames;
  }
  // Split: a dark background shows as a two-pixel divider between the halves; the status goes
  // bottom left, above the caption (top right belongs to the quaternion half's HUD).
  if (!overlay.status.empty()) {
    HudBlock b = status_block(overlay, font, t, width, height, 0.5f * static_cast<float>(width));
    b.anchor = Anchor::BottomLeft;
    b.offset.y = -(bottom_reserve - 2 * margin);
    place_block(b, font, width, height);
    add_panel(over, b, "status");
  }
  FrameData back;
  back.width = width;
  back.height = height;
  back.clear = {0.04f, 0.04f, 0.05f, 1.0f};
  frames.push_back(back);
  const int left_w = std::max(1, width / 2 - 1);
  const int right_x = std::min(width - 1, width / 2 + 1);
  const struct {
    Mode mode;
    int x, w;
  } halves[] = {{Mode::Euler, 0, left_w}, {Mode::Quaternion, right_x, width - right_x}};
  for (const auto& h : halves) {
    std::vector<Rect> shared;
    for (const NamedRect& p : over.panels)
      shared.push_back(Rect::of(p.rect).moved(-static_cast<float>(h.x), 0.0f));
    const std::string name = mode_name(h.mode);
    frames.push_back(
        build_view(s, h.mode, font, t, h.x, h.w, height, shared, bottom_reserve, name + ": "));
    frames.back().panels.insert(frames.back().panels.begin(),
                                {"view " + name, {0, 0, static_cast<float>(h.w), static_cast<float>(height)}});
  }
  frames.push_back(std::move(over));
  return frames;
}

}  // namespace gd
