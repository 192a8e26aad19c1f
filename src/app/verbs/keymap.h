// Keys and mouse -> commands. The viewer translates its window system's key codes into Key; the
// key table here is the only place that knows what a key does: each binding is a script line
// (run through the verb table) or a driver action, and the help overlay's key rows are derived
// from it. Pure: no window system here.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "app/state/drag.h"
#include "app/verbs/command.h"

namespace gd {

// One row a kind of key:
// clang-format off
enum class Key {
  Unknown,
  A, B, C, D, E, F, G, H, I, J, K, L, M, N, O, P, Q, R, S, T, U, V, W, X, Y, Z,
  Num0, Num1, Num2, Num3, Num4, Num5, Num6, Num7, Num8, Num9,
  Space, Enter, Escape, Tab, Minus, Plus, F1, Home, PageUp, PageDown, Period,
  Count  // not a key: the number of them
};
// clang-format on
std::string key_name(Key k);  // "W", "Space", "Esc", "+", ...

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

// What a key or the mouse gives: a state command or a driver action.
using Input = std::variant<Command, DriverAction>;

struct KeyBinding {
  Key key = Key::Unknown;
  bool shift = false;       // with Shift held
  bool repeats = false;     // a key held down repeats it
  bool fine = false;        // a finer step of the same key without Shift (shown beside it)
  bool on_release = false;  // acts when the key is let go, not when it goes down
  std::string text;         // the script line, or the driver action described
  Input input;
  const char* group = "";  // the help row it is listed in (one row a group)
};
// The key table, in the order the help overlay shows it.
const std::vector<KeyBinding>& key_bindings();

// Press: the key went down; Repeat: the keyboard repeats it while held; Release: it was let go
// after a press this window saw.
enum class KeyEvent { Press, Repeat, Release };
// The input for a key event, or nullopt when the event does nothing. A shifted key with no
// binding of its own does what the key does without Shift. Esc acts on release: a window that
// opens while Esc is still held (a key stuck down after the previous window closed on its press
// repeats into the new one) must not close at once.
std::optional<Input> map_key(Key key, Mods mods, KeyEvent event);

// The left button on the 3D view at `at` (0..1 of the view, app/state/drag.h): press, move and
// release make `drag` commands, as a script's drag line does in one; the cursor over the view
// with no button held makes `hover`.
Command grab_command(GrabStep step, const glm::dvec2& at);
Command hover_command(const std::optional<glm::dvec2>& at);

// Right drag, or Shift + left drag, by (dx, dy) screen pixels, x right and y down: orbit the
// camera.
Command drag_command(double dx, double dy);
// Wheel by `notches` (positive: away from the user): zoom in.
Command scroll_command(double notches);

// The help overlay's key rows, one a group: "W / S", "nudge x 5 / -5", "pitch about X, ...".
struct KeyHelp {
  std::string keys;
  std::string does;  // the commands, from the bindings
  std::string what;  // the group's label
};
std::vector<KeyHelp> key_help();
// The keys that repeat while held, for the help overlay: "W S A D Q E + -".
std::string repeating_keys();

// Every binding, one a line, "KEY<TAB>shift|-<TAB>TEXT" (key_name, then the script line or the
// driver action): `gimbal-demo --key-table`, which tests read so that keys added later are
// pressed too.
std::string key_table_listing();

}  // namespace gd
