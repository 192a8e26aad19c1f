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
  Mode,            // mode euler|quaternion|matrix
  Order,           // order XYZ ... ZYZ
  Frame,           // frame global|local
  Euler,           // euler A B C        (degrees: outer, middle, inner)
  Turn,            // turn outer|middle|inner D
  Rotate,          // [repeat N] rotate x|y|z D   (quaternion and matrix modes)
  Renormalise,     // renormalise on|off
  Orthonormalise,  // orthonormalise on|off
  Exaggerate,      // exaggerate off|BITS
  Reset,           // reset
  View,            // view front|side|top|three-quarter  or  view YAW PITCH DISTANCE
  Screenshot,      // screenshot NAME.png
  Hud,             // hud on|off
  Caption,         // caption TEXT
};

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
  std::string text;  // screenshot path or caption
};

// Caps that keep a typo from hanging the demo or the CI job.
constexpr std::uint64_t kMaxRepeat = 100'000'000;
constexpr double kMaxDegrees = 1e6;
constexpr int kMinExaggerateBits = 4;
constexpr int kMaxExaggerateBits = 23;

struct ParseResult {
  std::optional<Command> command;  // empty for a blank or comment line when error is empty
  std::string error;               // what is wrong, without file or line
};

// Parses one script line ('#' starts a comment).
ParseResult parse_command(std::string_view line);

// Whether a command may run in a mode; returns the problem, or empty when it may.
std::string mode_problem(const Command& c, Mode mode);

// Applies one command. Screenshot commands change nothing here; the caller writes the image.
// Throws std::logic_error for a command the mode does not allow (mode_problem not empty).
void apply(DemoState& s, const Command& c);

// Named camera views; nullopt for an unknown name.
std::optional<Camera> named_view(std::string_view name);

}  // namespace gd
