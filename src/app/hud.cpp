#include "app/hud.h"

#include <cmath>
#include <cstdio>
#include <string>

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
  add_orientation(b, s);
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
}

void add_matrix(HudBlock& b, const DemoState& s) {
  add(b, "ACCUMULATED MATRIX  float 3x3");
  add(b, std::string("frame ") + frame_name(s.frame) +
             (s.frame == Frame::Global ? "  R <- dR R  (world axes)" : "  R <- R dR  (body axes)"),
      palette::kDim);
  add_orientation(b, s);
  const float err = s.matrix.orthonormality_error();
  add(b, "||R^T R - I|| = " + fmt("%.2e", err), err > 1e-3f ? palette::kLock : palette::kText);
  add(b, "det R = " + fmt("%.6f", s.matrix.det()));
  add(b, std::string("re-orthonormalise ") + (s.matrix.orthonormalise_enabled() ? "on" : "off"));
  if (s.matrix.exaggerate_bits() > 0)
    add(b, "DRIFT EXAGGERATED: " + std::to_string(s.matrix.exaggerate_bits()) +
               " mantissa bits (float: 24)",
        palette::kLock);
}

}  // namespace

float hud_em_px(int frame_height, float scale) {
  return 0.036f * static_cast<float>(frame_height) * scale;
}

HudBlock hud_main(const DemoState& s, float size_px) {
  HudBlock b;
  b.anchor = Anchor::TopLeft;
  b.size_px = size_px;
  switch (s.mode) {
    case Mode::Euler: add_euler(b, s); break;
    case Mode::Quaternion: add_quaternion(b, s); break;
    case Mode::Matrix: add_matrix(b, s); break;
  }
  return b;
}

HudBlock hud_caption(const DemoState& s, float size_px) {
  HudBlock b;
  b.anchor = Anchor::BottomCentre;
  b.size_px = size_px;
  if (!s.caption.empty()) add(b, s.caption);
  return b;
}

}  // namespace gd
