#include "app/hud.h"

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <string>

#include "app/keymap.h"
#include "app/palette.h"
#include "core/quaternion_math.h"

namespace gd {

namespace {

std::string fmt(const char* f, double v) {
  if (std::fabs(v) < 5e-7) v = 0.0;  // no "-0.000"
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string matrix_row(const glm::mat3& r, int row) {
  return fmt("%+.3f", r[0][row]) + " " + fmt("%+.3f", r[1][row]) + " " + fmt("%+.3f", r[2][row]);
}

void add(HudBlock& b, std::string text, glm::vec4 color = palette::kText) {
  b.lines.push_back({std::move(text), color});
}

const char* gimbal_word(int k) { return k == 0 ? "outer " : k == 1 ? "middle" : "inner "; }

std::string lock_bar(double measure) {
  const int filled = static_cast<int>(std::lround(measure * 10.0));
  return "[" + std::string(static_cast<size_t>(filled), '#') +
         std::string(static_cast<size_t>(10 - filled), '.') + "]";
}

void add_orientation(HudBlock& b, const DemoState& s, Mode shown) {
  add(b, "q  " + format_quat(s.orientation_quat_in(shown), 3));
  const glm::mat3 r = s.orientation_in(shown);
  add(b, "R  " + matrix_row(r, 0));
  add(b, "   " + matrix_row(r, 1));
  add(b, "   " + matrix_row(r, 2));
}

void add_euler(HudBlock& b, const DemoState& s) {
  const EulerOrder& o = s.order;
  add(b, "EULER GIMBALS  " + o.name() + (o.is_proper() ? "  proper Euler" : "  Tait-Bryan"));
  const auto lower = [](Axis a) { return static_cast<char>(axis_letter(a) - 'A' + 'a'); };
  add(b, std::string("R = R") + lower(o.axes[0]) + "(a) R" + lower(o.axes[1]) + "(b) R" +
             lower(o.axes[2]) + "(c)",
      palette::kDim);
  add(b, "intrinsic: outer turns first", palette::kDim);
  const char* names = "abc";
  for (int k = 0; k < 3; ++k) {
    add(b, std::string(gimbal_word(k)) + " " + axis_letter(o.axes[k]) + "  " + names[k] + " = " +
               fmt("%7.1f", s.angles[k]) + "\xc2\xb0",
        palette::axis(o.axes[k]));
  }
  const LockInfo lock = lock_info(o, s.angles);
  add(b, "lock " + fmt("%.3f", lock.measure) + " " + lock_bar(lock.measure) +
             (lock.locked ? " LOCKED" : lock.near ? " near lock" : ""),
      lock.near ? palette::kLock : palette::kText);
  if (lock.near) {
    add(b, std::string("outer ") + axis_letter(o.axes[0]) + " and inner " + axis_letter(o.axes[2]) +
               " axes " + (lock.locked ? "are parallel:" : "almost parallel:"),
        palette::kLock);
    add(b, "no gimbal turns about (" + fmt("%.2f", lock.lost.x) + ", " + fmt("%.2f", lock.lost.y) +
               ", " + fmt("%.2f", lock.lost.z) + ")",
        palette::kLock);
  }
  add_orientation(b, s, Mode::Euler);
  // Each of these appears only when its flag is on.
  if (s.mode == Mode::Split && s.follow)
    add(b, "follows the quaternion: the angles it needs", palette::kDim);
  if (s.animation && s.animation->kind == Animation::Kind::Interpolate)
    add(b, "lerp of the three angles  t = " + fmt("%.2f", s.animation->fraction()),
        palette::kTrailStack);
  if (s.trail) add(b, "trail: path of the nose", palette::kTrailStack);
  if (!s.note.empty()) add(b, s.note, palette::kLock);
}

// The title, the frame and its product rule ("q <- dq q"), and q and R.
void add_accumulated(HudBlock& b, const DemoState& s, Mode shown, const char* title,
                     const char* global, const char* local) {
  add(b, title);
  add(b, std::string("frame ") + frame_name(s.frame) + "  " +
             (s.frame == Frame::Global ? global : local),
      palette::kDim);
  add_orientation(b, s, shown);
}

void add_quaternion(HudBlock& b, const DemoState& s) {
  add_accumulated(b, s, Mode::Quaternion, "ACCUMULATED QUATERNION", "q <- dq q  (world axes)",
                  "q <- q dq  (body axes)");
  add(b, "|q| = " + fmt("%.7f", s.quat.length()));
  add(b, std::string("renormalise ") + (s.quat.renormalise_enabled() ? "on" : "off") +
             "  count " + std::to_string(s.quat.renormalisations()),
      s.quat.renormalise_enabled() ? palette::kText : palette::kLock);
  if (s.animation && s.animation->kind == Animation::Kind::Interpolate)
    add(b, "slerp  t = " + fmt("%.2f", s.animation->fraction()), palette::kTrailModel);
  if (s.trail) add(b, "trail: path of the nose", palette::kTrailModel);
}

void add_matrix(HudBlock& b, const DemoState& s) {
  add_accumulated(b, s, Mode::Matrix, "ACCUMULATED MATRIX  float 3x3", "R <- dR R  (world axes)",
                  "R <- R dR  (body axes)");
  const float err = s.matrix.orthonormality_error();
  char e[32];
  std::snprintf(e, sizeof e, "%.2e", static_cast<double>(err));  // small errors are the point
  add(b, std::string("||R^T R - I|| = ") + e, err > 1e-3f ? palette::kLock : palette::kText);
  add(b, "det R = " + fmt("%.6f", s.matrix.det()));
  add(b, std::string("re-orthonormalise ") + (s.matrix.orthonormalise_enabled() ? "on" : "off"));
  if (s.matrix.exaggerate_bits() > 0)
    add(b, "DRIFT EXAGGERATED: " + std::to_string(s.matrix.exaggerate_bits()) +
               " mantissa bits (float: 24)",
        palette::kLock);
  if (s.trail) add(b, "trail: path of the nose", palette::kTrailModel);
}

}  // namespace

float hud_em_px(int frame_height, float scale) {
  return 0.036f * static_cast<float>(frame_height) * scale;
}

HudBlock hud_main(const DemoState& s, Mode shown, float size_px) {
  HudBlock b;
  b.anchor = Anchor::TopLeft;
  b.size_px = size_px;
  switch (shown) {
    case Mode::Euler: add_euler(b, s); break;
    case Mode::Quaternion: add_quaternion(b, s); break;
    case Mode::Matrix: add_matrix(b, s); break;
    case Mode::Split: break;  // two views, each built as euler or quaternion (frame_builder)
  }
  return b;
}

HudBlock hud_caption(const DemoState& s, const TextMetrics& m, float max_width) {
  HudBlock b;
  b.anchor = Anchor::BottomCentre;
  b.size_px = m.em;
  if (s.caption.empty()) return b;
  if (max_width <= 0.0f || m.measure(s.caption) <= max_width) {
    add(b, s.caption);
    return b;
  }
  // Too wide for the frame: break at spaces into lines of at most max_width (a longer word gets
  // a line of its own).
  std::string line;
  size_t i = 0;
  while (i < s.caption.size()) {
    size_t j = s.caption.find(' ', i);
    if (j == std::string::npos) j = s.caption.size();
    const std::string word = s.caption.substr(i, j - i);
    if (!line.empty() && m.measure(line + " " + word) > max_width) {
      add(b, line);
      line.clear();
    }
    if (!word.empty()) line += (line.empty() ? "" : " ") + word;
    i = j + 1;
  }
  if (!line.empty()) add(b, line);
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
    case Anchor::BottomCentre:
      origin = {std::round((fw - w) * 0.5f) - m.pad, fh - m.margin - size.y};
      break;
    case Anchor::Centre:
      origin = {std::round((fw - w) * 0.5f) - m.pad, std::round((fh - h) * 0.5f) - m.pad};
      break;
  }
  origin += glm::round(b.offset);
  b.rect = {origin, origin + size};
}

HudBlock hud_help(const std::vector<std::string>& scenes, float size_px) {
  HudBlock b;
  b.anchor = Anchor::Centre;
  b.size_px = size_px;
  b.panel = {0.0f, 0.0f, 0.0f, 0.88f};
  add(b, "KEYS  (H or F1 closes this)", palette::kLock);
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
  add(b, "held down, " + repeating_keys() + " repeat", palette::kDim);
  add(b, "");
  if (scenes.empty()) {
    add(b, "LECTURE SCENES: none found (assets/scenes/*.txt)", palette::kLock);
    return b;
  }
  add(b, "LECTURE SCENES  (assets/scenes/*.txt, key = number)", palette::kLock);
  // As many "N title" entries to a line as fit the width of the key table.
  std::string line;
  for (size_t i = 0; i < scenes.size(); ++i) {
    const std::string entry = std::to_string(i + 1) + " " + scenes[i];
    if (!line.empty() && line.size() + 3 + entry.size() > width) {
      add(b, line);
      line.clear();
    }
    line += (line.empty() ? "" : "   ") + entry;
  }
  if (!line.empty()) add(b, line);
  return b;
}

HudBlock hud_status(const std::vector<std::string>& lines, float size_px) {
  HudBlock b;
  b.anchor = Anchor::TopRight;
  b.size_px = size_px;
  for (size_t i = 0; i < lines.size(); ++i)
    if (!lines[i].empty()) add(b, lines[i], i == 0 ? palette::kDim : palette::kLock);
  return b;
}

}  // namespace gd
