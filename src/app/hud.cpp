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

void add_orientation(HudBlock& b, const DemoState& s) {
  add(b, "q  " + format_quat(s.orientation_quat(), 3));
  const glm::mat3 r = s.orientation();
  add(b, "R  " + matrix_row(r, 0));
  add(b, "   " + matrix_row(r, 1));
  add(b, "   " + matrix_row(r, 2));
}

void add_euler(HudBlock& b, const DemoState& s, bool in_split) {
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
  add_orientation(b, s);
  // Lines added with the viewer: each appears only when its flag is on.
  if (in_split && s.follow)
    add(b, "follows the quaternion: the angles it needs", palette::kDim);
  if (s.animation && s.animation->kind == Animation::Kind::Interpolate)
    add(b, "lerp of the three angles  t = " + fmt("%.2f", s.animation->fraction()),
        palette::kTrailStack);
  if (s.trail) add(b, "trail: path of the nose", palette::kTrailStack);
  if (!s.note.empty()) add(b, s.note, palette::kLock);
}

void add_quaternion(HudBlock& b, const DemoState& s) {
  add(b, "ACCUMULATED QUATERNION");
  add(b, std::string("frame ") + frame_name(s.frame) +
             (s.frame == Frame::Global ? "  q <- dq q  (world axes)" : "  q <- q dq  (body axes)"),
      palette::kDim);
  add_orientation(b, s);
  add(b, "|q| = " + fmt("%.7f", s.quat.length()));
  add(b, std::string("renormalise ") + (s.quat.renormalise_enabled() ? "on" : "off") +
             "  count " + std::to_string(s.quat.renormalisations()),
      s.quat.renormalise_enabled() ? palette::kText : palette::kLock);
  if (s.animation && s.animation->kind == Animation::Kind::Interpolate)
    add(b, "slerp  t = " + fmt("%.2f", s.animation->fraction()), palette::kTrailModel);
  if (s.trail) add(b, "trail: path of the nose", palette::kTrailModel);
}

void add_matrix(HudBlock& b, const DemoState& s) {
  add(b, "ACCUMULATED MATRIX  float 3x3");
  add(b, std::string("frame ") + frame_name(s.frame) +
             (s.frame == Frame::Global ? "  R <- dR R  (world axes)" : "  R <- R dR  (body axes)"),
      palette::kDim);
  add_orientation(b, s);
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

HudBlock hud_main(const DemoState& s, float size_px, bool in_split) {
  HudBlock b;
  b.anchor = Anchor::TopLeft;
  b.size_px = size_px;
  switch (s.mode) {
    case Mode::Euler: add_euler(b, s, in_split); break;
    case Mode::Quaternion: add_quaternion(b, s); break;
    case Mode::Matrix: add_matrix(b, s); break;
    case Mode::Split: break;  // two views, each built as euler or quaternion (scene_builder)
  }
  return b;
}

HudBlock hud_caption(const DemoState& s, float size_px, size_t max_chars) {
  HudBlock b;
  b.anchor = Anchor::BottomCentre;
  b.size_px = size_px;
  if (s.caption.empty()) return b;
  if (max_chars == 0 || s.caption.size() <= max_chars) {
    add(b, s.caption);
    return b;
  }
  // Too wide for the frame: break at spaces into lines of at most max_chars (a longer word gets
  // a line of its own).
  std::string line;
  size_t i = 0;
  while (i < s.caption.size()) {
    size_t j = s.caption.find(' ', i);
    if (j == std::string::npos) j = s.caption.size();
    const std::string word = s.caption.substr(i, j - i);
    if (!line.empty() && line.size() + 1 + word.size() > max_chars) {
      add(b, line);
      line.clear();
    }
    if (!word.empty()) line += (line.empty() ? "" : " ") + word;
    i = j + 1;
  }
  if (!line.empty()) add(b, line);
  return b;
}

float hud_block_height(size_t lines, float size_px) {
  // As the renderer lays a block out: DejaVu Sans Mono's line height is 1.164 em, the panel pads
  // 0.45 em above and below, the margin is 0.5 em; the atlas is baked at a whole pixel size.
  const float em = std::max(6.0f, std::round(size_px));
  return static_cast<float>(lines) * std::ceil(1.164f * em) + 2.0f * std::round(0.45f * em) +
         std::round(0.5f * em);
}

size_t caption_chars(int frame_width, float size_px) {
  // DejaVu Sans Mono advances 0.602 em a character; margin and padding take about 2 em.
  const float usable = static_cast<float>(frame_width) - 2.0f * size_px;
  return static_cast<size_t>(std::max(10.0f, usable / (0.602f * size_px)));
}

HudBlock hud_help(const std::vector<std::string>& scenes, float size_px) {
  HudBlock b;
  b.anchor = Anchor::Centre;
  b.size_px = size_px;
  b.panel = {0.0f, 0.0f, 0.0f, 0.88f};
  add(b, "KEYS  (H or F1 closes this)", palette::kLock);
  size_t width = 0;
  for (const KeyHelp& k : key_help()) {
    char line[160];
    std::snprintf(line, sizeof line, "%-13s %s", k.keys.c_str(), k.action.c_str());
    add(b, line, k.keys.empty() ? palette::kDim : palette::kText);
    width = std::max(width, std::string(line).size());
  }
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
