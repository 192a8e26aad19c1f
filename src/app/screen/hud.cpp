#include "app/screen/hud.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/screen/palette.h"
#include "app/verbs/keymap.h"

namespace gd {

namespace {}  // namespace

float hud_em_px(int frame_height, float scale) {
  return 0.036f * static_cast<float>(frame_height) * scale;
}

std::vector<std::string> wrap_words(const std::string& text, size_t columns,
                                    const std::string& indent) {
  const auto length = [](const std::string& t) { return decode_utf8(t).size(); };
  std::vector<std::string> lines;
  std::string line;
  for (const std::string& word : caption_groups(text)) {  // never inside "(float: 24)"
    if (!line.empty() && length(line) + 1 + length(word) > columns) {
      lines.push_back(line);
      line = indent;
    }
    line += (line.empty() || line == indent ? "" : " ") + word;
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

namespace {

// A number, as a caption writes one: "90", "-0.940,", "12,500", "1/60", "3x3", "30°/s", "(160,".
bool number_like(const std::string& token) {
  size_t i = 0;
  while (i < token.size() && (token[i] == '(' || token[i] == '[')) ++i;
  if (i < token.size() && (token[i] == '-' || token[i] == '+')) ++i;
  if (i >= token.size() || !std::isdigit(static_cast<unsigned char>(token[i]))) return false;
  while (i < token.size() &&
         (std::isdigit(static_cast<unsigned char>(token[i])) || token[i] == '.' ||
          token[i] == ',' || token[i] == '/' || token[i] == 'x'))
    ++i;
  const std::string rest = token.substr(i);
  for (const char* unit : {"", "\u00b0", "\u00b0/s", "%", ")", "]", ";", ":", "),", "];"})
    if (rest == unit) return true;
  return false;
}

// Symbols that bind the words on both sides: "R = Ry", "R <- dR", "a - c".
bool binds_both_sides(const std::string& token) {
  for (const char* op :
       {"=", "<-", "->", "+", "-", "\u2248", "\u2192", "\u00d7", "\u00b7", "!=", "\u2260"})
    if (token == op) return true;
  return false;
}

}  // namespace

std::vector<std::string> caption_groups(const std::string& text) {
  std::vector<std::string> tokens;
  for (size_t i = 0; i <= text.size();) {
    size_t j = text.find(' ', i);
    if (j == std::string::npos) j = text.size();
    if (j > i) tokens.push_back(text.substr(i, j - i));
    i = j + 1;
  }
  std::vector<std::string> groups;
  int depth = 0;      // open ( and [ not yet closed
  bool norm = false;  // inside ||...||
  bool glue = false;  // the next token joins the last group
  // The group holding this clause's last "=" (none: -1). A line must not start inside an
  // equation's chain: "R = Ry' Rx / Ry = [0 1 0; ...]" reads as Ry = that matrix, and
  // "det / R = 0.97" as R = 0.97.
  int equals = -1;
  const auto ends_clause = [](const std::string& t) {
    const char c = t.back();
    return c == ',' || c == ';' || c == ':' || c == '.';
  };
  const auto merge_from = [&](size_t first) {
    while (groups.size() > first + 1) {
      groups[groups.size() - 2] += " " + groups.back();
      groups.pop_back();
    }
  };
  for (const std::string& t : tokens) {
    const bool op = binds_both_sides(t);
    if (t == "=" && !groups.empty() && depth == 0 && !norm) {
      // The operands between two "=" of one chain are one group; and the word before the left
      // operand, where no clause ends there ("det R = 1").
      if (equals >= 0) merge_from(static_cast<size_t>(equals));
      else if (groups.size() >= 2 && !ends_clause(groups[groups.size() - 2]))
        merge_from(groups.size() - 2);
    }
    if (!groups.empty() && (glue || depth > 0 || norm || op)) groups.back() += " " + t;
    else groups.push_back(t);
    if (t == "=" && depth == 0 && !norm) equals = static_cast<int>(groups.size()) - 1;
    if (depth == 0 && !norm && ends_clause(t)) equals = -1;
    for (size_t k = 0; k < t.size(); ++k) {
      if (t[k] == '(' || t[k] == '[') ++depth;
      if ((t[k] == ')' || t[k] == ']') && depth > 0) --depth;
      if (t.compare(k, 2, "||") == 0) {
        norm = !norm;
        ++k;
      }
    }
    // A number keeps with the word after it ("8 mantissa", "0 1 0"), unless a clause ends there.
    const char last = t.back();
    glue = op || (number_like(t) && last != ',' && last != ';' && last != ':' && last != ')' &&
                  last != ']');
  }
  return groups;
}

std::vector<std::string> balanced_lines(const std::string& text, const TextMetrics& m,
                                        float max_width, bool keep_groups) {
  std::vector<std::string> words;
  if (keep_groups) {
    words = caption_groups(text);
  } else {
    for (size_t i = 0; i <= text.size();) {
      size_t j = text.find(' ', i);
      if (j == std::string::npos) j = text.size();
      if (j > i) words.push_back(text.substr(i, j - i));
      i = j + 1;
    }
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

HudBlock hud_caption(const DemoState& s, const TextMetrics& m, float max_width, bool keep_groups) {
  HudBlock b;
  b.anchor = Anchor::BottomCentre;
  b.size_px = m.em;
  // Opaque: the grid and the split view's divider must not show through the words.
  b.panel = {0.03f, 0.035f, 0.045f, 1.0f};
  const std::string text = s.caption_earlier ? "Earlier: " + s.caption : s.caption;
  for (std::string& line : balanced_lines(text, m, max_width, keep_groups))
    add_line(b, std::move(line));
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

HudBlock hud_help(const std::vector<std::string>& scenes, float size_px, HelpForm form) {
  HudBlock b;
  b.anchor = Anchor::Centre;
  b.size_px = size_px;
  // Opaque: nothing of the scene or the HUD shows through the key rows.
  b.panel = {0.03f, 0.035f, 0.045f, 1.0f};
  // At the legible minimum a window holds about 32 lines, so the overlay spends none on spacing.
  add_line(b, "KEYS  (H or F1 closes this; held down, " + repeating_keys() + " repeat)",
           palette::kLock);
  const std::vector<KeyHelp> rows = key_help();
  size_t does = 0;
  for (const KeyHelp& k : rows) does = std::max(does, k.does.size());
  // The short form leaves out the script line each key runs (`--commands` lists them). What a
  // key is for goes in lines under one another where it is long ("euler, quaternion, ..."),
  // so that a row of the full form fits 76 characters (a 4:3 screen at the legible minimum).
  const bool short_form = form == HelpForm::Short;
  const size_t what_width = short_form ? 22 : 76 - (14 + does + 2);  // short: two 36-column halves
  std::vector<std::string> keys;
  for (const KeyHelp& k : rows) {
    const std::vector<std::string> what = wrap_words(k.what, what_width, "");
    for (size_t i = 0; i < what.size(); ++i) {
      char line[200];
      if (short_form)
        std::snprintf(line, sizeof line, "%-13s %s", i ? "" : k.keys.c_str(), what[i].c_str());
      else
        std::snprintf(line, sizeof line, "%-13s %-*s  %s", i ? "" : k.keys.c_str(),
                      static_cast<int>(does), i ? "" : k.does.c_str(), what[i].c_str());
      keys.push_back(line);
    }
  }
  size_t width = 0;
  for (const std::string& k : keys) width = std::max(width, decode_utf8(k).size());
  if (scenes.empty() || form == HelpForm::Numbers) {
    for (std::string& k : keys) add_line(b, std::move(k));
    add_line(b,
             scenes.empty() ? "LECTURE SCENES: none found"
                            : "SCENES  1 .. " + std::to_string(scenes.size()) +
                                  "  (each shows its title as it starts)",
             scenes.empty() ? palette::kLock : palette::kText);
    return b;
  }
  if (form == HelpForm::Stacked) {
    for (std::string& k : keys) add_line(b, std::move(k));
    // As many "N title" entries to a line as fit the width of the key table, after the heading.
    std::string line = "SCENES ";
    for (size_t i = 0; i < scenes.size(); ++i) {
      const std::string entry = std::to_string(i + 1) + " " + scenes[i];
      if (!line.empty() && line.size() + 3 + entry.size() > width) {
        add_line(b, line);
        line.clear();
      }
      line += (line.empty() ? "" : i == 0 ? " " : "   ") + entry;
    }
    if (!line.empty()) add_line(b, line);
    return b;
  }
  // Two columns: the keys, and beside them the scenes one a line (continuing the keys below the
  // scenes where the keys are the longer list).
  std::vector<std::string> right = {"SCENES"};
  for (size_t i = 0; i < scenes.size(); ++i)
    right.push_back(std::to_string(i + 1) + " " + scenes[i]);
  const size_t total = keys.size() + right.size(), tall = (total + 1) / 2;
  // A key's lines stay together: the left column ends where a key's row does.
  size_t split = std::min(keys.size(), tall);
  while (split < keys.size() && keys[split][0] == ' ') ++split;
  std::vector<std::string> left(keys.begin(), keys.begin() + static_cast<long>(split));
  right.insert(right.begin(), keys.begin() + static_cast<long>(left.size()), keys.end());
  for (size_t i = 0; i < std::max(left.size(), right.size()); ++i) {
    std::string line = i < left.size() ? left[i] : "";
    if (i < right.size()) line += std::string(width + 3 - decode_utf8(line).size(), ' ') + right[i];
    add_line(b, line);
  }
  return b;
}

HudBlock hud_status(const std::vector<std::string>& lines, const TextMetrics& m, float max_width) {
  HudBlock b;
  b.anchor = Anchor::TopRight;
  b.size_px = m.em;
  for (size_t i = 0; i < lines.size(); ++i)
    for (std::string& l : balanced_lines(lines[i], m, max_width))
      add_line(b, std::move(l), i == 0 ? palette::kDim : palette::kLock);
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
