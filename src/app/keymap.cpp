#include "app/keymap.h"

#include <cmath>

namespace gd {

namespace {

Command make(CommandKind kind) {
  Command c;
  c.kind = kind;
  return c;
}

Command nudge(Axis axis, double sign, const Mods& m) {
  Command c = make(CommandKind::Nudge);
  c.axis = axis;
  c.degrees = sign * (m.shift ? kFineStepDegrees : kStepDegrees);
  return c;
}

Command toggle(CommandKind kind) {
  Command c = make(kind);
  c.op = SwitchOp::Toggle;
  return c;
}

Command stepped(CommandKind kind, int step) {
  Command c = make(kind);
  c.step = step;
  return c;
}

Command scene(int number) {
  Command c = make(CommandKind::Scene);
  c.repeat = static_cast<std::uint64_t>(number);
  return c;
}

}  // namespace

std::optional<Command> map_key(Key key, Mods m, bool repeat) {
  // Keys that turn (and HUD size) repeat while held; a held toggle would flicker.
  switch (key) {
    // Pitch about X, yaw about Y, roll about Z (DESIGN.md body axes). +X turns the nose (+Z)
    // down, +Y turns it to the left wing (+X), +Z lowers the right wing (-X): W nose down,
    // A yaw left, E roll right, as in a flight simulator.
    case Key::W: return nudge(Axis::X, +1, m);
    case Key::S: return nudge(Axis::X, -1, m);
    case Key::A: return nudge(Axis::Y, +1, m);
    case Key::D: return nudge(Axis::Y, -1, m);
    case Key::Q: return nudge(Axis::Z, -1, m);
    case Key::E: return nudge(Axis::Z, +1, m);
    case Key::Plus: return stepped(CommandKind::HudScale, +1);
    case Key::Minus: return stepped(CommandKind::HudScale, -1);
    default: break;
  }
  if (repeat) return std::nullopt;
  switch (key) {
    case Key::M: return stepped(CommandKind::Mode, m.shift ? -1 : 1);
    case Key::G: return toggle(CommandKind::Frame);
    case Key::O: return stepped(CommandKind::Order, m.shift ? -1 : 1);
    case Key::R: return make(CommandKind::Reset);
    case Key::N: return toggle(CommandKind::Renormalise);
    case Key::B: return toggle(CommandKind::Orthonormalise);
    case Key::F: {
      Command c = make(CommandKind::Follow);
      c.op = SwitchOp::Toggle;
      return c;
    }
    case Key::T: return toggle(CommandKind::Trail);
    case Key::C:
    case Key::Home: {
      Command c = make(CommandKind::View);
      c.camera = *named_view("three-quarter");
      return c;
    }
    case Key::P: return make(CommandKind::Screenshot);  // empty name: the viewer numbers it
    case Key::H:
    case Key::F1: return toggle(CommandKind::Help);
    case Key::Space:
    case Key::Enter: return make(CommandKind::Step);
    case Key::L: return stepped(CommandKind::Scene, m.shift ? -1 : 1);
    case Key::Num0: return scene(0);
    case Key::Num1: return scene(1);
    case Key::Num2: return scene(2);
    case Key::Num3: return scene(3);
    case Key::Num4: return scene(4);
    case Key::Num5: return scene(5);
    case Key::Num6: return scene(6);
    case Key::Num7: return scene(7);
    case Key::Num8: return scene(8);
    case Key::Num9: return scene(9);
    case Key::Escape: return make(CommandKind::Quit);
    default: return std::nullopt;
  }
}

Command drag_command(double dx, double dy) {
  // Dragging right turns the scene right (the camera left); dragging down tilts it towards the
  // viewer (the camera up).
  Command c = make(CommandKind::Orbit);
  c.camera = {-dx * kOrbitDegreesPerPixel, dy * kOrbitDegreesPerPixel, 0.0};
  return c;
}

Command scroll_command(double notches) {
  Command c = make(CommandKind::Zoom);
  c.factor = std::pow(kZoomPerNotch, notches);
  return c;
}

const std::vector<KeyHelp>& key_help() {
  static const std::vector<KeyHelp> table = {
      {"W / S", "pitch about X: +5 / -5 deg (nose down / up)"},
      {"A / D", "yaw about Y: +5 / -5 deg (nose left / right)"},
      {"Q / E", "roll about Z: -5 / +5 deg (left / right wing down)"},
      {"Shift+turn", "fine steps of 1 deg; hold a key to repeat"},
      {"", "euler: turns the X/Y/Z gimbal; quaternion, matrix:"},
      {"", "about the world (global) or body (local) axis"},
      {"M / Shift+M", "mode: euler, quaternion, matrix, split"},
      {"G", "frame: global / local"},
      {"O / Shift+O", "next / previous rotation order (all 12)"},
      {"R", "reset the orientation"},
      {"N", "renormalise the quaternion on / off"},
      {"B", "re-orthonormalise the matrix on / off"},
      {"F", "split: the stack follows the quaternion"},
      {"T", "nose trail on / off"},
      {"+ / -", "HUD bigger / smaller"},
      {"P", "screenshot gimbal-demo-NNNN.png (current folder)"},
      {"drag / wheel", "orbit / zoom the camera"},
      {"C or Home", "back to the default view"},
      {"1 .. 9", "lecture scene; 0 leaves it"},
      {"L / Shift+L", "next / previous lecture scene"},
      {"Space", "next step of the scene (or skip ahead)"},
      {"H or F1", "this help"},
      {"Esc", "quit"},
  };
  return table;
}

}  // namespace gd
