// The one place where input becomes a state change. Script lines are parsed into Commands, and
// the keyboard builds the same Commands; apply() is the only code that edits a DemoState.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "app/state.h"

namespace gd {

enum class CommandKind {
  Mode,            // mode euler|quaternion|matrix|split|next|previous
  Order,           // order XYZ ... ZYZ|next|previous   (next cycles all 12, both families)
  Frame,           // frame global|local|toggle
  Euler,           // euler A B C        (degrees: outer, middle, inner)
  Turn,            // turn outer|middle|inner D
  Rotate,          // [repeat N] rotate x|y|z D   (quaternion and matrix modes)
  Renormalise,     // renormalise on|off|toggle|now
  Orthonormalise,  // orthonormalise on|off|toggle|now
  Exaggerate,      // exaggerate off|BITS
  Reset,           // reset
  View,            // view front|side|top|three-quarter  or  view YAW PITCH DISTANCE
  Screenshot,      // screenshot NAME.png  (from the key: empty text, the viewer numbers it)
  Hud,             // hud on|off
  Caption,         // caption TEXT
  // Added with the viewer.
  Nudge,        // nudge x|y|z D: euler turns the gimbal about that axis, quaternion and matrix
                //   rotate about it in the frame, split does both (the keys W/S A/D Q/E)
  HudScale,     // hud bigger|smaller
  Help,         // help on|off|toggle
  Orbit,        // orbit DYAW DPITCH   (the camera, relative; mouse drag)
  Zoom,         // zoom FACTOR         (camera distance times FACTOR; mouse wheel)
  Trail,        // trail on|off|toggle|clear  (records the nose tip; off also removes it, clear
                //   removes the points and goes on recording)
  Ghost,        // ghost [LABEL] | ghost at X Y Z [LABEL] | ghost clear  (a translucent copy)
  Follow,       // follow on|off|toggle (split: the stack follows the quaternion)
  Defaults,     // defaults            (everything as at start except HUD size and visibility)
  Animate,      // animate SECONDS turn|nudge|rotate ...  or  animate SECONDS repeat N rotate ...
  Interpolate,  // interpolate SECONDS A B C  (stack: lerp of angles; quaternion: slerp)
  Wait,         // wait SECONDS        (scripts in the viewer; headless runs straight on)
  Step,         // step                (the viewer waits for Space; headless runs straight on)
  // Internal and key-only: no script syntax.
  Tick,   // advance the running animation by one tick (on: run it to its end)
  Scene,  // key: lecture scene number `repeat` (1-based; 0 leaves the scene), or with `step`
          //   +1/-1 the next/previous one
  Quit,   // key: close the viewer
};

// How a switch command changes its flag.
enum class SwitchOp { Set, Toggle, Now };

struct Command {
  CommandKind kind = CommandKind::Reset;
  Mode mode = Mode::Euler;
  EulerOrder order = default_order();
  Frame frame = Frame::Global;
  EulerAngles angles{0.0};
  Gimbal gimbal = Gimbal::Outer;
  Axis axis = Axis::X;
  double degrees = 0.0;
  std::uint64_t repeat = 1;
  bool on = false;
  int bits = 0;
  Camera camera;
  std::string text;  // screenshot path, caption or ghost label
  SwitchOp op = SwitchOp::Set;  // switches and frame; Now: "now", "trail clear", "ghost clear"
  int step = 0;  // mode, order, scene: +1 next, -1 previous; hud scale: +1 bigger, -1 smaller
  double seconds = 0.0;  // animate, interpolate, wait
  double factor = 1.0;   // zoom
  CommandKind inner = CommandKind::Turn;  // animate: the command that is spread over time
};

// Caps that keep a typo from hanging the demo or the CI job.
constexpr std::uint64_t kMaxRepeat = 100'000'000;
constexpr double kMaxDegrees = 1e6;
constexpr int kMinExaggerateBits = 4;
constexpr int kMaxExaggerateBits = 23;
constexpr double kMaxSeconds = 600.0;
constexpr float kMinHudScale = 0.5f, kMaxHudScale = 2.5f, kHudScaleStep = 1.15f;
constexpr double kMinViewDistance = 1.5, kMaxViewDistance = 30.0;

struct ParseResult {
  std::optional<Command> command;  // empty for a blank or comment line when error is empty
  std::string error;               // what is wrong, without file or line
};

// Parses one script line ('#' starts a comment).
ParseResult parse_command(std::string_view line);

// Whether a command may run in a mode; returns the problem, or empty when it may.
std::string mode_problem(const Command& c, Mode mode);

// Applies one command. Screenshot, Wait, Step, Scene and Quit change nothing here: the script
// player and the viewer act on them. A command that changes the orientation while an animation
// runs first finishes that animation (a key press skips to its end).
// Throws std::logic_error for a command the mode does not allow (mode_problem not empty).
void apply(DemoState& s, const Command& c);

// Script ticks for a duration (at least 1 for a timed command).
int ticks_for(double seconds);

// The mode after a `mode` command in `current` (follows next/previous).
Mode mode_after(const Command& c, Mode current);

// The gimbal a nudge about `axis` turns in `order`: the innermost one about that axis (proper
// Euler orders name an axis twice); nullopt when no gimbal turns about it (Z in XYX).
std::optional<Gimbal> gimbal_for_axis(const EulerOrder& order, Axis axis);

// Named camera views; nullopt for an unknown name.
std::optional<Camera> named_view(std::string_view name);

}  // namespace gd
