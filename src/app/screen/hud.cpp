#include "app/screen/hud.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/screen/palette.h"
#include "app/verbs/keymap.h"

namespace gd {

namespace {

void add(HudBlock& b, std::string text, glm::vec4 color = palette::kText) {
  b.lines.push_back({std::move(text), color});
}

}  // namespace

float hud_em_px(int frame_height, float scale) {
  return 0.036f * static_cast<float>(frame_height) * scale;
}

std::vector<std::string> wrap_words(const std::string& text, size_t columns,
                                    const std::string& indent) {
  const auto length = [](const std::string& t) { return decode_utf8(t).size(); };
  std::vector<std::string> lines;
  std::string line;
  size_t i = 0;
  while (i <= text.size()) {
    size_t j = text.find(' ', i);
    if (j == std::string::npos) j = text.size();
    const std::string word = text.substr(i, j - i);
    if (!line.empty() && length(line) + 1 + length(word) > columns) {
      lines.push_back(line);
      line = indent;
    }
    if (!word.empty()) line += (line.empty() || line == indent ? "" : " ") + word;
    i = j + 1;
  }
  if (!line.empty() && line != indent) lines.push_back(line);
  return lines;
}

namespace {

// Greedy lines of at most `width` pixels (a word wider than that gets a line of its own).
std::vector<std::string> greedy(const std::vector<std::string>& words, const TextMetrics& m,
                                float width) {
  std::vector<std::string> lines;
  std::string line;
  for (const std::string& w : words) {
    if (!line.empty() && m.measure(line + " " + w) > width) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + w;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace

std::vector<std::string> balanced_lines(const std::string& text, const TextMetrics& m,
                                        float max_width) {
  std::vector<std::string> words;
  for (size_t i = 0; i <= text.size();) {
    size_t j = text.find(' ', i);
    if (j == std::string::npos) j = text.size();
    if (j > i) words.push_back(text.substr(i, j - i));
    i = j + 1;
  }
  if (words.empty()) return {};
  std::vector<std::string> lines = greedy(words, m, max_width);
  if (lines.size() < 2) return lines;
  // As many lines as the width needs, each as short as that many lines allow: the narrowest
  // width that still gives no more lines.
  float lo = 0.0f, hi = max_width;
  for (int k = 0; k < 24; ++k) {
    const float mid = 0.5f * (lo + hi);
    if (greedy(words, m, mid).size() <= lines.size()) hi = mid;
    else lo = mid;
  }
  return greedy(words, m, hi);
}

HudBlock hud_caption(const DemoState& s, const TextMetrics& m, float max_width) {
  HudBlock b;
  b.anchor = Anchor::BottomCentre;
  b.size_px = m.em;
  for (std::string& line : balanced_lines(s.caption, m, max_width)) add(b, std::move(line));
  return b;
}

float caption_width(int frame_width, const TextMetrics& m) {
  // A caption may come closer to the sides than the corner panels' margin: a quarter em.
  return static_cast<float>(frame_width) - 2.0f * (m.pad + std::round(0.25f * m.em));
}

void place_block(HudBlock& b, const FontFace& font, int frame_width, int frame_height) {
  const TextMetrics m = font.metrics(b.size_px);
  float w = 0;
  for (const HudLine& l : b.lines) w = std::max(w, m.measure(l.text));
  const float h = m.line_height * static_cast<float>(b.lines.size());
  const glm::vec2 size(w + 2 * m.pad, h + 2 * m.pad);
  const auto fw = static_cast<float>(frame_width), fh = static_cast<float>(frame_height);
  glm::vec2 origin(0.0f);
  switch (b.anchor) {
    case Anchor::TopLeft: origin = {m.margin, m.margin}; break;
    case Anchor::TopRight: origin = {fw - m.margin - size.x, m.margin}; break;
    case Anchor::BottomLeft: origin = {m.margin, fh - m.margin - size.y}; break;
    case Anchor::BottomRight: origin = {fw - m.margin - size.x, fh - m.margin - size.y}; break;
    case Anchor::BottomCentre:
      origin = {std::round((fw - w) * 0.5f) - m.pad, fh - m.margin - size.y};
      break;
    case Anchor::Fixed: return;  // placed by its builder
    case Anchor::Centre:
      origin = {std::round((fw - w) * 0.5f) - m.pad, std::round((fh - h) * 0.5f) - m.pad};
      break;
  }
  origin += glm::round(b.offset);
  b.rect = {origin, origin + size};
}

HudBlock hud_help(const std::vector<std::string>& scenes, float size_px, bool titles) {
  HudBlock b;
  b.anchor = Anchor::Centre;
  b.size_px = size_px;
  // Opaque: nothing of the scene or the HUD shows through the key rows.
  b.panel = {0.03f, 0.035f, 0.045f, 1.0f};
  // At the legible minimum a window holds about 32 lines, so the overlay spends none on spacing.
  add(b, "KEYS  (H or F1 closes this; held down, " + repeating_keys() + " repeat)", palette::kLock);
  size_t width = 0;
  const std::vector<KeyHelp> rows = key_help();
  size_t does = 0;
  for (const KeyHelp& k : rows) does = std::max(does, k.does.size());
  for (const KeyHelp& k : rows) {
    char line[200];
    std::snprintf(line, sizeof line, "%-13s %-*s  %s", k.keys.c_str(), static_cast<int>(does),
                  k.does.c_str(), k.what.c_str());
    add(b, line);
    width = std::max(width, std::string(line).size());
  }
  if (scenes.empty()) {
    add(b, "LECTURE SCENES: none found", palette::kLock);
    return b;
  }
  if (!titles) {
    add(b,
        "SCENES  1 .. " + std::to_string(scenes.size()) + "  (each shows its title as it starts)");
    return b;
  }
  // As many "N title" entries to a line as fit the width of the key table, after the heading.
  std::string line = "SCENES ";
  for (size_t i = 0; i < scenes.size(); ++i) {
    const std::string entry = std::to_string(i + 1) + " " + scenes[i];
    if (!line.empty() && line.size() + 3 + entry.size() > width) {
      add(b, line);
      line.clear();
    }
    line += (line.empty() ? "" : i == 0 ? " " : "   ") + entry;
  }
  if (!line.empty()) add(b, line);
  return b;
}

HudBlock hud_status(const std::vector<std::string>& lines, const TextMetrics& m, float max_width) {
  HudBlock b;
  b.anchor = Anchor::TopRight;
  b.size_px = m.em;
  for (size_t i = 0; i < lines.size(); ++i)
    for (std::string& l : balanced_lines(lines[i], m, max_width))
      add(b, std::move(l), i == 0 ? palette::kDim : palette::kLock);
  return b;
}

float min_text_em(const FontFace& font, int frame_height) {
  // The smallest whole-pixel em whose line is at least 3% of the frame's height.
  const float want = 0.03f * static_cast<float>(frame_height);
  int em = baked_em_px(want / 1.2f);
  while (font.metrics(static_cast<float>(em)).line_height < want) ++em;
  while (em > 6 && font.metrics(static_cast<float>(em - 1)).line_height >= want) --em;
  return static_cast<float>(em);
}

}  // namespace gd
