#include "app/screen/plot_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/screen/layout.h"
#include "app/screen/palette.h"
#include "app/state/plot_history.h"

namespace gd {

bool plot_shown(const DemoState& s) { return s.plot != PlotKind::Off && s.hud && !s.help; }

namespace {

constexpr const char* kDegree = "\xc2\xb0";
const glm::vec4 kPanelColour{0.0f, 0.0f, 0.0f, 0.55f};
const glm::vec4 kAreaColour{0.0f, 0.0f, 0.0f, 0.35f};
const glm::vec4 kBandColour{palette::kLock.r, palette::kLock.g, palette::kLock.b, 0.2f};

using Value = double (*)(const PlotSample&, int);

// One line of the chart and its legend entry.
struct Series {
  std::string label;
  glm::vec4 colour;
  float dash;  // dash length in line widths; 0: solid
  Value value;
  int index;
  bool wraps;  // an angle: at +-180 degrees the line leaves one edge and comes back at the other
};

std::vector<Series> series_of(const DemoState& s) {
  if (s.plot == PlotKind::Speed) {
    const Value stack = [](const PlotSample& x, int) { return x.speed_stack; };
    const Value body = [](const PlotSample& x, int) { return x.speed_body; };
    if (s.mode == Mode::Split)
      return {{"stack", palette::kTrailStack, 0.0f, stack, 0, false},
              {"quaternion", palette::kTrailModel, 3.0f, body, 0, false}};
    return {{"body", s.mode == Mode::Euler ? palette::kTrailStack : palette::kTrailModel, 0.0f,
             body, 0, false}};
  }
  const bool angles = s.plot == PlotKind::Angles;
  const Value angle = [](const PlotSample& x, int k) { return x.angles[k]; };
  const Value rate = [](const PlotSample& x, int k) { return x.rates[k]; };
  const char* gimbal[] = {"outer ", "middle ", "inner "};
  const float dash[] = {0.0f, 3.0f, 1.0f};  // solid, dashed, dotted
  std::vector<Series> out;
  for (int k = 0; k < 3; ++k) {
    const Axis a = s.order.axes[static_cast<size_t>(k)];
    out.push_back({gimbal[k] + std::string(1, axis_letter(a)), palette::axis(a), dash[k],
                   angles ? angle : rate, k, angles});
  }
  return out;
}

std::string title_of(const DemoState& s) {
  const std::string deg = kDegree;
  switch (s.plot) {
    case PlotKind::Angles:
      return s.mode == Mode::Quaternion || s.mode == Mode::Matrix ? "Euler angles read back, " + deg
                                                                  : "Euler angles, " + deg;
    case PlotKind::Rates:
      // There, the rates of the angles read back from q or R: at lock they jump (scene 10's
      // quaternion drag), where q itself just turns.
      return s.mode == Mode::Quaternion || s.mode == Mode::Matrix
                 ? "Euler rates read back, " + deg + "/s"
                 : "Euler angle rates, " + deg + "/s";
    case PlotKind::Speed: return "angular speed, " + deg + "/s";
    case PlotKind::Off: break;
  }
  return {};
}

// The near-lock band belongs to the stack's angles and rates.
bool has_band(const DemoState& s) { return s.plot != PlotKind::Speed; }

// 1, 2 or 5 times a power of ten, at least v (> 0).
double nice_ceiling(double v) {
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= v * (1.0 - 1e-12)) return m * p;
  return 10.0 * p;
}

struct Scale {
  double lo, hi;
  std::vector<double> ticks;
};

Scale scale_of(const DemoState& s, const std::vector<Series>& series, long long t0) {
  if (s.plot == PlotKind::Angles) return {-180.0, 180.0, {-180.0, -90.0, 0.0, 90.0, 180.0}};
  double most = 0.0;
  for (const PlotSample& x : s.history.samples) {
    if (x.tick < t0) continue;
    for (const Series& l : series) {
      const double v = l.value(x, l.index);
      if (std::isfinite(v)) most = std::max(most, std::fabs(v));
    }
  }
  const double top = nice_ceiling(std::max(most, 10.0));  // at least 10 deg/s: noise stays flat
  if (s.plot == PlotKind::Speed) return {0.0, top, {0.0, top / 2, top}};
  return {-top, top, {-top, -top / 2, 0.0, top / 2, top}};
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::fabs(v) < 1e-9 ? 0.0 : v);
  return buf;
}

// Where the parts of the panel go, at one text size.
struct Geometry {
  TextMetrics m;
  int rows = 1;         // text rows above the chart: the title's, and the legend's below it
  float width = 2.0f;   // of the chart's lines
  float sample = 0.0f;  // a legend entry's line sample
  Rect panel, area;
  std::vector<glm::vec2> entries;  // each legend entry's (x from the title's start, row)
};

// A legend entry's width: the series' line sample and label, or the band's square and label.
std::vector<float> entry_widths(const Geometry& g, const std::vector<Series>& series, bool band) {
  const float gap = std::round(0.4f * g.m.em);
  std::vector<float> w;
  for (const Series& l : series) w.push_back(g.sample + gap + g.m.measure(l.label));
  if (band) w.push_back(g.m.em + gap + g.m.measure("near lock"));
  return w;
}

// The legend beside the title where all of it fits there, else in rows below it, each entry
// on the row it still fits on (a narrow plot wraps its legend rather than shrinking its text).
// Sets g.entries and g.rows.
void flow_legend(Geometry& g, const std::vector<float>& widths, float title_w, float room) {
  const float space = g.m.em;
  float all = 0.0f;
  for (float w : widths) all += w + space;
  g.entries.clear();
  float x = title_w + 1.5f * g.m.em;
  int row = 0;
  if (x + all - space > room) x = room + 1.0f;  // the first entry starts the second row
  for (float w : widths) {
    if (x > 0.0f && x + w > room) {
      ++row;
      x = 0.0f;
    }
    g.entries.push_back({x, static_cast<float>(row)});
    x += w + space;
  }
  g.rows = row + 1;
}

// The text rows, the half lines above and below the chart (its top and bottom labels), the
// time labels' row and the padding.
float text_height(const TextMetrics& m, int rows) {
  return 2 * m.pad + static_cast<float>(rows + 2) * m.line_height + std::round(0.3f * m.em);
}

float y_label_width(const TextMetrics& m, const Scale& sc) {
  float w = 0.0f;
  for (double t : sc.ticks) w = std::max(w, m.measure(number(t)));
  return w;
}

// The largest text size from `em` down to `min_em` at which the legend fits and the panel stays
// within its share; at `min_em` it is used whatever the room.
Geometry geometry(const DemoState& s, const FontFace& font, float em, float min_em, int width,
                  int height, float margin, float bottom, const Scale& sc,
                  const PlotShares& shares) {
  const std::vector<Series> series = series_of(s);
  const std::string title = title_of(s);
  const float inner = static_cast<float>(width) - 2 * margin;
  const float most = shares.most * bottom, chart = shares.chart * static_cast<float>(height);
  Geometry g;
  g.width = std::max(2.0f, std::round(0.0035f * static_cast<float>(height)));
  for (float size = std::floor(std::max(em, min_em));;
       size = std::max(min_em, std::floor(size * 0.92f))) {
    g.m = font.metrics(size);
    g.sample = std::max(2.0f * g.m.em, 12.0f * g.width);
    const std::vector<float> widths = entry_widths(g, series, has_band(s));
    const float room = inner - 2 * g.m.pad, title_w = g.m.measure(title);
    flow_legend(g, widths, title_w, room);
    const bool fits = std::max(title_w, *std::max_element(widths.begin(), widths.end())) <= room;
    const float text = text_height(g.m, g.rows);
    float h = std::min(chart, most - text);
    if ((fits && h >= 2.5f * g.m.line_height) || size <= min_em) {
      h = std::max(h, 2.5f * g.m.line_height);
      g.panel = {margin, std::round(bottom - text - h), margin + inner, bottom};
      const float top = g.panel.t + g.m.pad + (static_cast<float>(g.rows) + 0.5f) * g.m.line_height;
      const float left = g.panel.l + g.m.pad + y_label_width(g.m, sc) + std::round(0.4f * g.m.em);
      const float right = g.panel.r - g.m.pad - 0.5f * g.m.measure("now");
      g.area = {std::round(left), std::round(top), std::round(right), std::round(top + h)};
      return g;
    }
  }
}

// A line of text whose line box starts at (x, y), in a block of its own.
HudBlock text_at(const TextMetrics& m, float x, float y, const std::string& text,
                 const glm::vec4& colour) {
  HudBlock b;
  b.anchor = Anchor::Fixed;
  b.size_px = m.em;
  b.panel = glm::vec4(0.0f);  // the panel's own background is behind it
  b.lines.push_back({text, colour});
  b.rect = {std::round(x - m.pad), std::round(y - m.pad), std::round(x + m.measure(text) + m.pad),
            std::round(y + m.line_height + m.pad)};
  return b;
}

Stroke line(std::vector<glm::vec2> points, const glm::vec4& colour, float width,
            float dash = 0.0f) {
  return {std::move(points), colour, width, dash};
}

void add_legend(PlotPanel& p, const Geometry& g, const DemoState& s,
                const std::vector<Series>& series) {
  const TextMetrics& m = g.m;
  const float gap = std::round(0.4f * m.em);
  const float x0 = g.panel.l + m.pad, y0 = g.panel.t + m.pad;
  p.text.push_back(text_at(m, x0, y0, title_of(s), palette::kText));
  const auto at = [&](size_t i) {
    return glm::vec2(x0 + g.entries[i].x, y0 + g.entries[i].y * m.line_height);
  };
  for (size_t i = 0; i < series.size(); ++i) {
    const Series& l = series[i];
    const glm::vec2 q = at(i);
    const float mid = q.y + 0.5f * m.line_height;
    p.strokes.push_back(
        line({{q.x, mid}, {q.x + g.sample, mid}}, l.colour, g.width, l.dash * g.width));
    p.text.push_back(text_at(m, q.x + g.sample + gap, q.y, l.label, l.colour));
  }
  if (!has_band(s)) return;
  const glm::vec2 q = at(series.size());
  p.fills.push_back(
      {{q.x, q.y + 0.15f * m.line_height, q.x + m.em, q.y + 0.85f * m.line_height}, kBandColour});
  p.text.push_back(text_at(m, q.x + m.em + gap, q.y, "near lock", palette::kLock));
}

struct Chart {
  Rect area;
  Scale scale;
  long long now = 0;
  float x(long long tick) const {
    return area.r - static_cast<float>(now - tick) / static_cast<float>(kPlotTicks) * area.width();
  }
  float y(double v) const {
    return area.b - static_cast<float>((v - scale.lo) / (scale.hi - scale.lo)) * area.height();
  }
};

void add_axes(PlotPanel& p, const Geometry& g, const Chart& c) {
  const TextMetrics& m = g.m;
  const Rect& a = c.area;
  const float thin = std::max(1.0f, std::round(static_cast<float>(g.width) / 3.0f));
  for (int sec = 0; sec <= kPlotSeconds; ++sec) {
    const float x = c.x(c.now - static_cast<long long>(sec) * kTicksPerSecond);
    p.strokes.push_back(line({{x, a.t}, {x, a.b}}, palette::kGrid, thin));
  }
  for (double t : c.scale.ticks) {
    const float y = c.y(t);
    p.strokes.push_back(
        line({{a.l, y}, {a.r, y}}, t == 0.0 ? palette::kDim : palette::kGrid, thin));
    const std::string label = number(t);
    p.text.push_back(text_at(m, a.l - std::round(0.4f * m.em) - m.measure(label),
                             y - 0.5f * m.line_height, label, palette::kDim));
  }
  p.strokes.push_back(
      line({{a.l, a.t}, {a.r, a.t}, {a.r, a.b}, {a.l, a.b}, {a.l, a.t}}, palette::kDim, thin));
  const float below = a.b + 0.5f * m.line_height + std::round(0.3f * m.em);
  const struct {
    int sec;
    const char* text;
  } times[] = {{kPlotSeconds, "-10 s"}, {kPlotSeconds / 2, "-5 s"}, {0, "now"}};
  for (const auto& t : times) {
    const float x = c.x(c.now - static_cast<long long>(t.sec) * kTicksPerSecond);
    p.text.push_back(text_at(m, x - 0.5f * m.measure(t.text), below, t.text, palette::kDim));
  }
}

// Spans of samples near lock, shaded across the chart.
void add_band(PlotPanel& p, const DemoState& s, const Chart& c, long long t0) {
  const auto& h = s.history.samples;
  for (size_t i = 0; i < h.size(); ++i) {
    if (!h[i].near || h[i].tick < t0) continue;
    size_t j = i;
    while (j + 1 < h.size() && h[j + 1].near) ++j;
    const float x1 = j + 1 < h.size() ? c.x(h[j + 1].tick) : c.x(h[j].tick);
    p.fills.push_back(
        {{c.x(h[i].tick), c.area.t, std::max(x1, c.x(h[i].tick) + 1.0f), c.area.b}, kBandColour});
    i = j;
  }
}

// One series as polylines: a break where a sample does not join or has no value, and at a
// wrap-around the line runs to the edge and comes back from the other one.
void add_series(PlotPanel& p, const Series& l, const DemoState& s, const Chart& c, long long t0,
                float width) {
  std::vector<glm::vec2> run;
  const auto flush = [&] {
    if (run.size() >= 2) p.strokes.push_back(line(run, l.colour, width, l.dash * width));
    run.clear();
  };
  double prev = 0.0;
  long long prev_tick = 0;
  for (const PlotSample& x : s.history.samples) {
    const double v = l.value(x, l.index);
    if (x.tick < t0 || !std::isfinite(v)) {
      flush();
      continue;
    }
    if (!x.joined) flush();
    if (!run.empty() && l.wraps && std::fabs(v - prev) > 180.0) {
      const double d = std::remainder(v - prev, 360.0), edge = d > 0 ? 180.0 : -180.0;
      const float xe =
          c.x(prev_tick) + static_cast<float>((edge - prev) / d) * (c.x(x.tick) - c.x(prev_tick));
      run.push_back({xe, c.y(edge)});
      flush();
      run.push_back({xe, c.y(-edge)});
    }
    run.push_back({c.x(x.tick), c.y(v)});
    prev = v;
    prev_tick = x.tick;
  }
  flush();
}

}  // namespace

PlotPanel plot_panel(const DemoState& s, const FontFace& font, float em, float min_em, int width,
                     int height, float margin, float bottom, const PlotShares& shares) {
  const std::vector<Series> series = series_of(s);
  const long long t0 = s.history.now - kPlotTicks;
  Scale scale = scale_of(s, series, t0);
  const Geometry g = geometry(s, font, em, min_em, width, height, margin, bottom, scale, shares);
  // A short chart keeps every other tick, so that its labels do not touch.
  const float step = g.area.height() / static_cast<float>(scale.ticks.size() - 1);
  if (step < 1.2f * g.m.line_height && scale.ticks.size() > 3)
    scale.ticks = {scale.ticks.front(), scale.ticks[scale.ticks.size() / 2], scale.ticks.back()};
  PlotPanel p;
  p.rect = {g.panel.l, g.panel.t, g.panel.r, g.panel.b};
  p.fills.push_back({p.rect, kPanelColour});
  p.fills.push_back({{g.area.l, g.area.t, g.area.r, g.area.b}, kAreaColour});
  const Chart c{g.area, scale, s.history.now};
  if (has_band(s)) add_band(p, s, c, t0);
  add_axes(p, g, c);
  for (const Series& l : series) add_series(p, l, s, c, t0, g.width);
  add_legend(p, g, s, series);
  return p;
}

}  // namespace gd
