// Keys and mouse -> Commands. The viewer translates its window system's key codes into Key; this
// table is the only place that knows what a key does, and the help overlay and the README list
// it. Pure: no window system here.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/commands.h"

namespace gd {

enum class Key {
  Unknown,
  A, B, C, D, E, F, G, H, I, J, K, L, M, N, O, P, Q, R, S, T, U, V, W, X, Y, Z,
  Num0, Num1, Num2, Num3, Num4, Num5, Num6, Num7, Num8, Num9,
  Space, Enter, Escape, Tab, Minus, Plus, F1, Home,
};

struct Mods {
  bool shift = false;
  bool ctrl = false;
  bool alt = false;
};

// Degrees per press of W/S, A/D, Q/E, and with Shift held (fine steps).
constexpr double kStepDegrees = 5.0;
constexpr double kFineStepDegrees = 1.0;
// Mouse: degrees of camera orbit per screen pixel dragged; distance factor per wheel notch.
constexpr double kOrbitDegreesPerPixel = 0.3;
constexpr double kZoomPerNotch = 0.9;

// The command for a key press, or nullopt when the key does nothing. `repeat` is a press the
// keyboard repeats while the key is held: only turning keys, HUD size and nothing else repeat.
std::optional<Command> map_key(Key key, Mods mods, bool repeat);

// Mouse drag by (dx, dy) screen pixels, x right and y down: orbit the camera.
Command drag_command(double dx, double dy);
// Wheel by `notches` (positive: away from the user): zoom in.
Command scroll_command(double notches);

// The key table, in the order the help overlay and the README show it.
struct KeyHelp {
  std::string keys;    // "W / S"
  std::string action;  // "pitch: nudge x +5 / -5 (nose down / up)"
};
const std::vector<KeyHelp>& key_help();

}  // namespace gd
