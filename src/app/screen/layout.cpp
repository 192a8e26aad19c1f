#include "app/screen/layout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

#include "app/state/drag.h"

namespace gd {

Rect Rect::united(const Rect& o) const {
  if (empty()) return o;
  if (o.empty()) return *this;
  return {std::min(l, o.l), std::min(t, o.t), std::max(r, o.r), std::max(b, o.b)};
}

Rect largest_free(const Rect& area, const std::vector<Rect>& panels) {
  // Every free rectangle that cannot grow has its sides on the area's or the panels' edges.
  std::vector<float> xs = {area.l, area.r}, ys = {area.t, area.b};
  for (const Rect& p : panels) {
    xs.insert(xs.end(), {std::clamp(p.l, area.l, area.r), std::clamp(p.r, area.l, area.r)});
    ys.insert(ys.end(), {std::clamp(p.t, area.t, area.b), std::clamp(p.b, area.t, area.b)});
  }
  std::sort(xs.begin(), xs.end());
  std::sort(ys.begin(), ys.end());
  Rect best;
  const auto better = [](const Rect& a, const Rect& b) {
    const float sa = std::min(a.width(), a.height()), sb = std::min(b.width(), b.height());
    return sa != sb ? sa > sb : a.width() * a.height() > b.width() * b.height();
  };
  for (size_t i = 0; i < xs.size(); ++i)
    for (size_t j = i + 1; j < xs.size(); ++j)
      for (size_t k = 0; k < ys.size(); ++k)
        for (size_t n = ys.size(); n-- > k + 1;) {  // tallest first: stop at the first that fits
          const Rect c{xs[i], ys[k], xs[j], ys[n]};
          if (c.empty()) break;
          if (std::none_of(panels.begin(), panels.end(),
                           [&](const Rect& p) { return c.meets(p); })) {
            if (better(c, best)) best = c;
            break;
          }
        }
  return best;
}

Rect StageRoom::largest() const { return largest_free(area, panels); }

namespace {

// A sphere's extent in tangent space (x / depth, y / depth of the view space, camera looking
// down -z), along one axis: the two tangent lines from the eye.
void tangent_range(float along, float depth, float radius, float& lo, float& hi) {
  const float d = std::sqrt(along * along + depth * depth);
  if (depth <= radius || d <= radius) {  // the eye is inside or beside it: all of the view
    lo = -1e4f;
    hi = 1e4f;
    return;
  }
  const float theta = std::atan2(along, depth), alpha = std::asin(radius / d);
  lo = std::tan(theta - alpha);
  hi = std::tan(theta + alpha);
}

struct Extent {
  float x0, x1, y0, y1;  // tangent space, y up
  glm::vec4 margin;      // pixels: left, top, right, bottom
};

Extent extent_of(const glm::mat4& view, const Keep& k) {
  const glm::vec3 c = glm::vec3(view * glm::vec4(k.centre, 1.0f));
  Extent e{};
  tangent_range(c.x, -c.z, k.radius, e.x0, e.x1);
  tangent_range(c.y, -c.z, k.radius, e.y0, e.y1);
  e.margin = k.margin;
  return e;
}

// Where the picture can sit for a scale of `k` pixels per tangent unit: the range of the centre's
// pixel column (x) and row (y) that keeps every extent inside `free`. Empty when lo > hi.
struct Room {
  float x_lo, x_hi, y_lo, y_hi;
  bool fits() const { return x_lo <= x_hi && y_lo <= y_hi; }
};

Room room(const std::vector<Extent>& ext, const Rect& free, float k) {
  Room r{-1e9f, 1e9f, -1e9f, 1e9f};
  for (const Extent& e : ext) {
    r.x_lo = std::max(r.x_lo, free.l - k * e.x0 + e.margin.x);
    r.x_hi = std::min(r.x_hi, free.r - k * e.x1 - e.margin.z);
    r.y_lo = std::max(r.y_lo, free.t + k * e.y1 + e.margin.y);  // rows grow downwards
    r.y_hi = std::min(r.y_hi, free.b + k * e.y0 - e.margin.w);
  }
  return r;
}

// The picture at `k` pixels per tangent unit with the origin's direction at pixel (cx, cy).
glm::mat4 projection_at(float fov_deg, int width, int height, float k, float cx, float cy) {
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  glm::mat4 proj = glm::perspective(glm::radians(fov_deg), w / h, 0.05f, 50.0f);
  // pixel x = cx + k * tx, pixel y = cy - k * ty, where (tx, ty) = (x, y) / depth.
  proj[0][0] = 2.0f * k / w;
  proj[1][1] = 2.0f * k / h;
  proj[2][0] = 1.0f - 2.0f * cx / w;
  proj[2][1] = 2.0f * cy / h - 1.0f;
  return proj;
}

// The keeps' extents, a group's as its members' common box.
std::vector<Extent> grouped_extents(const glm::mat4& view, const std::vector<Keep>& keep) {
  std::vector<Extent> ext;
  std::vector<int> group_at;  // ext's index of each group seen, by group
  for (const Keep& k : keep) {
    const Extent e = extent_of(view, k);
    if (k.group <= 0) {
      ext.push_back(e);
      continue;
    }
    if (group_at.size() <= static_cast<size_t>(k.group))
      group_at.resize(static_cast<size_t>(k.group) + 1, -1);
    int& at = group_at[static_cast<size_t>(k.group)];
    if (at < 0) {
      at = static_cast<int>(ext.size());
      ext.push_back(e);
      continue;
    }
    Extent& g = ext[static_cast<size_t>(at)];
    g.x0 = std::min(g.x0, e.x0);
    g.x1 = std::max(g.x1, e.x1);
    g.y0 = std::min(g.y0, e.y0);
    g.y1 = std::max(g.y1, e.y1);
    g.margin = glm::max(g.margin, e.margin);
  }
  return ext;
}

// The centres at which an extent meets a panel: an open box, for each extent and panel that can
// meet within `r` (the area's own range of centres).
struct Open {
  float x0, x1, y0, y1;
};
std::vector<Open> forbidden(const std::vector<Extent>& ext, const StageRoom& room, float k,
                            const Room& r) {
  std::vector<Open> no;
  for (const Extent& e : ext)
    for (const Rect& p : room.panels) {
      const Open o{p.l - k * e.x1 - e.margin.z, p.r - k * e.x0 + e.margin.x,
                   p.t + k * e.y0 - e.margin.w, p.b + k * e.y1 + e.margin.y};
      if (o.x1 > r.x_lo && o.x0 < r.x_hi && o.y1 > r.y_lo && o.y0 < r.y_hi) no.push_back(o);
    }
  return no;
}

// The row in [lo, hi] nearest `want` outside every open range of `rows` (sorted), if any.
std::optional<float> free_row(const std::vector<std::pair<float, float>>& rows, float lo, float hi,
                              float want) {
  std::optional<float> best;
  const auto consider = [&](float a, float b) {
    if (a > b) return;
    const float y = std::clamp(want, a, b);
    if (!best || std::abs(y - want) < std::abs(*best - want)) best = y;
  };
  float y = lo;  // the first row no range before covers
  for (const auto& [y0, y1] : rows) {
    if (y0 >= y) consider(y, std::min(y0, hi));
    y = std::max(y, y1);
    if (y > hi) return best;
  }
  consider(y, hi);
  return best;
}

// Where the origin's pixel may be at scale `k` with every extent inside the room's area and off
// its panels: the point nearest the middle of the area's own range, if any. A free point lies on
// the area's range's edges or a forbidden box's (slide one left until an edge stops it), so
// those are the columns tried; in each, the free rows between the forbidden boxes it crosses.
std::optional<glm::vec2> place_around(const std::vector<Extent>& ext, const StageRoom& room,
                                      float k) {
  const Room r = ::gd::room(ext, room.area, k);
  if (!r.fits()) return std::nullopt;
  const std::vector<Open> no = forbidden(ext, room, k, r);
  std::vector<float> xs = {r.x_lo, r.x_hi};
  for (const Open& o : no)
    for (float x : {o.x0, o.x1})
      if (x > r.x_lo && x < r.x_hi) xs.push_back(x);
  const glm::vec2 mid(0.5f * (r.x_lo + r.x_hi), 0.5f * (r.y_lo + r.y_hi));
  std::optional<glm::vec2> best;
  std::vector<std::pair<float, float>> rows;
  for (float x : xs) {
    rows.clear();
    for (const Open& o : no)
      if (o.x0 < x && x < o.x1) rows.push_back({o.y0, o.y1});
    std::sort(rows.begin(), rows.end());
    const std::optional<float> y = free_row(rows, r.y_lo, r.y_hi, mid.y);
    if (y && (!best || glm::length(glm::vec2(x, *y) - mid) < glm::length(*best - mid)))
      best = glm::vec2(x, *y);
  }
  return best;
}

}  // namespace

float framing_scale(const glm::mat4& proj, int width) {
  return 0.5f * proj[0][0] * static_cast<float>(width);
}

std::optional<glm::mat4> framed_around(const glm::mat4& view, float fov_deg, int width, int height,
                                       const StageRoom& room, const std::vector<Keep>& keep,
                                       float least, float gain) {
  const std::vector<Extent> ext = grouped_extents(view, keep);
  float lo = gain * least;
  if (!place_around(ext, room, lo)) return std::nullopt;
  // The largest scale the area alone allows bounds it.
  float hi = lo;
  while (hi < 1e5f && ::gd::room(ext, room.area, 2.0f * hi).fits()) hi *= 2.0f;
  hi *= 2.0f;
  for (int i = 0; i < 20; ++i) {
    const float mid = 0.5f * (lo + hi);
    (place_around(ext, room, mid) ? lo : hi) = mid;
  }
  const glm::vec2 at = *place_around(ext, room, lo);
  return projection_at(fov_deg, width, height, lo, at.x, at.y);
}

glm::mat4 framed_projection(const glm::mat4& view, float fov_deg, int width, int height,
                            const Rect& free, const std::vector<Keep>& keep, bool* fits) {
  std::vector<Extent> ext;
  for (const Keep& k : keep) ext.push_back(extent_of(view, k));
  // The largest scale that fits (feasibility only shrinks as the scale grows).
  float lo = 0.0f, hi = 1e5f;
  for (int i = 0; i < 48; ++i) {
    const float mid = 0.5f * (lo + hi);
    (room(ext, free, mid).fits() ? lo : hi) = mid;
  }
  const float k = std::max(lo, 1.0f);
  const Room r = room(ext, free, k);
  if (fits) *fits = r.fits();
  const float cx = r.fits() ? 0.5f * (r.x_lo + r.x_hi) : 0.5f * (free.l + free.r);
  const float cy = r.fits() ? 0.5f * (r.y_lo + r.y_hi) : 0.5f * (free.t + free.b);
  return projection_at(fov_deg, width, height, k, cx, cy);
}

Rect sphere_rect(const glm::mat4& view, const glm::mat4& proj, int width, int height,
                 const glm::vec3& centre, float radius) {
  const Extent e = extent_of(view, {centre, radius, glm::vec4(0.0f)});
  // ndc = proj[0][0] * tx - proj[2][0] (and the same for y), for the projections made here.
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  const auto px = [&](float tx) { return (proj[0][0] * tx - proj[2][0] + 1.0f) * 0.5f * w; };
  const auto py = [&](float ty) { return (1.0f - (proj[1][1] * ty - proj[2][1])) * 0.5f * h; };
  return {px(e.x0), py(e.y1), px(e.x1), py(e.y0)};
}

bool to_pixels(const glm::mat4& view_proj, int width, int height, const glm::vec3& p,
               glm::vec2& out) {
  const glm::vec4 clip = view_proj * glm::vec4(p, 1.0f);
  if (clip.w <= 1e-6f) return false;
  out = {(clip.x / clip.w + 1.0f) * 0.5f * static_cast<float>(width),
         (1.0f - clip.y / clip.w) * 0.5f * static_cast<float>(height)};
  return true;
}

glm::vec4 label_box(const Label& l, const FontFace& font) {
  const TextMetrics m = font.metrics(l.size_px);
  const float w = m.measure(l.text), base = 0.35f * m.em;
  return {w * 0.5f, m.ascent - base, w * 0.5f + 2.0f, m.line_height - m.ascent + base + 2.0f};
}

bool segment_meets(const Rect& r, const glm::vec2& a, const glm::vec2& b) {
  const glm::vec2 d = b - a;
  float t0 = 0.0f, t1 = 1.0f;
  const auto clip = [&](float p, float q) {  // p t <= q
    if (p == 0.0f) return q >= 0.0f;
    const float t = q / p;
    if (p < 0.0f) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    return t0 <= t1;
  };
  return clip(-d.x, a.x - r.l) && clip(d.x, r.r - a.x) && clip(-d.y, a.y - r.t) &&
         clip(d.y, r.b - a.y);
}

Rect box_at(const glm::vec2& at, const glm::vec4& box) {
  return {at.x - box.x, at.y - box.y, at.x + box.z, at.y + box.w};
}

void add_text_items(FrameData& f, const FontFace& font, const std::string& view) {
  for (const HudBlock& b : f.hud) {
    const TextMetrics m = font.metrics(b.size_px);
    // As the renderer lays the block out: the first baseline `ascent` below the padding.
    float top = b.rect.y + m.pad;
    const float left = b.rect.x + m.pad;
    for (const HudLine& line : b.lines) {
      if (!line.text.empty())
        f.texts.push_back({b.layout_name,
                           line.text,
                           {left, top, left + m.measure(line.text), top + m.line_height}});
      top += m.line_height;
    }
  }
  for (const Label& l : f.labels) {
    if (!l.shown || l.text.empty()) continue;
    const Rect r = box_at(l.at, label_box(l, font));
    f.texts.push_back({view, l.text, {r.l, r.t, r.r, r.b}});
  }
}

ScreenLayout screen_layout(const std::vector<FrameData>& frames, int width, int height) {
  ScreenLayout l;
  l.width = width;
  l.height = height;
  for (const FrameData& f : frames) {
    // Frame viewports are GL's, from the bottom left; the layout's origin is the top left.
    const float dx = static_cast<float>(f.x);
    const float dy = static_cast<float>(height - f.y - f.height);
    for (const NamedRect& p : f.panels)
      l.panels.push_back({p.name, p.rect + glm::vec4(dx, dy, dx, dy)});
    for (const NamedRect& i : f.placed)
      l.items.push_back({i.name, i.rect + glm::vec4(dx, dy, dx, dy)});
    if (!f.items.empty()) {
      const glm::dvec2 a = pixel_at(f, {0.0, 0.0}), b = pixel_at(f, {1.0, 1.0});
      l.drag_squares.push_back(glm::dvec4(a.x + dx, a.y + dy, b.x + dx, b.y + dy));
    }
  }
  // The text lines last, in drawing order.
  for (const FrameData& f : frames) {
    const float dx = static_cast<float>(f.x);
    const float dy = static_cast<float>(height - f.y - f.height);
    for (const TextItem& t : f.texts) {
      l.items.push_back({"text", t.rect + glm::vec4(dx, dy, dx, dy)});
      l.texts.push_back({t.panel, t.text, t.rect + glm::vec4(dx, dy, dx, dy)});
    }
  }
  return l;
}

namespace {

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
      continue;
    }
    out += c;
  }
  return out + "\"";
}

// `texts` (when given) holds the panel and text of the last items of `list`, the text lines.
void rects(std::ostringstream& o, const std::vector<NamedRect>& list,
           const std::vector<TextItem>* texts = nullptr) {
  const size_t first_text = texts ? list.size() - texts->size() : list.size();
  for (size_t i = 0; i < list.size(); ++i) {
    const glm::vec4& r = list[i].rect;
    o << (i ? ",\n  " : "\n  ") << "{\"name\": " << json_string(list[i].name);
    if (i >= first_text) {
      const TextItem& t = (*texts)[i - first_text];
      o << ", \"panel\": " << json_string(t.panel) << ", \"text\": " << json_string(t.text);
    }
    // Whole pixels, conservative: the rectangle covers every pixel the thing touches.
    o << ", \"rect\": [" << std::floor(r.x) << ", " << std::floor(r.y) << ", " << std::ceil(r.z)
      << ", " << std::ceil(r.w) << "]}";
  }
}

}  // namespace

std::string layout_json(const ScreenLayout& l) {
  std::ostringstream o;
  o << "{\"size\": [" << l.width << ", " << l.height << "],\n \"panels\": [";
  rects(o, l.panels);
  o << "],\n \"items\": [";
  rects(o, l.items, &l.texts);
  o << "],\n \"drag_squares\": [";
  for (size_t i = 0; i < l.drag_squares.size(); ++i) {
    const glm::dvec4& r = l.drag_squares[i];
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s[%.6f, %.6f, %.6f, %.6f]", i ? ", " : "", r.x, r.y, r.z, r.w);
    o << buf;
  }
  o << "]}\n";
  return o.str();
}

}  // namespace gd
