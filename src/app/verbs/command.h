// The command layer: one table of verbs (app/verbs/verb_table.cpp). Every script line and every key
// press becomes either a Command, which apply() runs on a DemoState, or a DriverAction, which the
// driver that plays the script (the headless player or the viewer session) acts on. Usage lines,
// help, the "known commands" list, the mode rule and `--commands` are all read from the rows.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "app/state/state.h"

namespace gd {

struct Verb;

// How a switch is set: `on`, `off`, `toggle`, or the verb's one-shot word (`renormalise now`,
// `trail clear`, `ghost clear`).
enum class Switch { On, Off, Toggle, Now };

// A parsed state command. The verb's parse function fills the fields its usage line names and
// its apply function reads them; the rest keep their defaults.
struct Command {
  const Verb* verb = nullptr;
  Switch sw = Switch::On;
  int step = 0;  // next/previous, bigger/smaller: +1 / -1
  Mode mode = Mode::Euler;
  EulerOrder order = default_order();
  Frame frame = Frame::Global;
  Gimbal gimbal = Gimbal::Outer;
  Axis axis = Axis::X;
  double degrees = 0.0;
  bool any_axis = false;       // rotate axis X Y Z D: the unit axis is in `vec`
  std::vector<double> values;  // set quaternion|matrix: the numbers as given
  glm::dvec3 vec{0.0};         // three angles, a place, or a camera (yaw, pitch, distance)
  std::uint64_t count = 1;
  double seconds = 0.0;
  double factor = 1.0;
  std::string text;                      // caption or label
  std::shared_ptr<const Command> inner;  // animate: the command spread over time

  const char* name() const;  // the verb's name
};

// What a driver does rather than the state: write a screenshot, let time pass, wait for the step
// key, start a lecture scene, quit. Scripts give the first three; keys give all of them.
struct DriverAction {
  enum class Kind { Screenshot, Wait, Step, Scene, Quit, Record };
  Kind kind = Kind::Quit;
  // screenshot, record: the file; empty: the viewer numbers it (record: the key, which starts
  // a recording or stops the one running)
  std::string path;
  bool stop = false;     // record stop
  double seconds = 0.0;  // wait
  int scene = 0;         // scene: 1-based number, 0 leaves the scene
  int step = 0;          // scene: +1 / -1 next / previous instead of a number; step: -1 back
};
std::string describe(const DriverAction& a);  // "quit", "scene 3", ... (help rows)

// Modes as a set, for a verb's mode rule.
using ModeSet = unsigned;
constexpr ModeSet mode_bit(Mode m) { return 1u << static_cast<unsigned>(m); }
constexpr ModeSet kAllModes = 0x1fu;  // every Mode
static_assert(kAllModes == (mode_bit(Mode::Complex) << 1) - 1, "kAllModes must name every Mode");

// One row of the verb table. Rows are built with state_verb() or driver_verb() and the
// modifiers below, so that a row reads as one sentence.
struct Verb {
  using Words = std::vector<std::string_view>;
  // Fills `c` from the words after the verb's name, up to a comment (`rest` is all of the line
  // after the name, comment included, for verbs that take text verbatim); returns the problem,
  // or "" when it parsed.
  using ParseFn = std::string (*)(const Words& args, std::string_view line, Command& c);
  using DriverParseFn = std::string (*)(const Words& args, std::string_view line, DriverAction& a);
  using ApplyFn = void (*)(DemoState& s, const Command& c);
  using NextModeFn = Mode (*)(const Command& c, Mode current);
  using CheckFn = std::string (*)(const DemoState& s, const Command& c);
  using SaysFn = std::string (*)(const DemoState& s);

  const char* name = "";
  const char* usage = "";  // the argument grammar, e.g. "x|y|z DEGREES"
  const char* help = "";   // one line
  ParseFn parse = nullptr;
  ApplyFn apply = nullptr;
  DriverParseFn driver = nullptr;  // instead of parse and apply: a driver action
  bool moves = false;              // changes the orientation: a running animation ends first
  ModeSet modes = kAllModes;
  const char* mode_why = "";       // "accumulates in quaternion and matrix modes"
  const char* mode_instead = "";   // verbs that do it elsewhere, "turn euler" (hints list those
                                   // that work in the mode at hand)
  NextModeFn next_mode = nullptr;  // for verbs that change the mode (script checks follow it)
  CheckFn check = nullptr;         // what else the state must allow (e.g. room for one more ghost)
  SaysFn says = nullptr;           // the new setting in words, shown briefly when a key changes it

  Verb moving() const;
  Verb checked(CheckFn f) const;
  Verb saying(SaysFn f) const;
  Verb only_in(ModeSet m, const char* why, const char* instead = "") const;
  Verb changes_mode(NextModeFn f) const;
};
Verb state_verb(const char* name, const char* usage, const char* help, Verb::ParseFn parse,
                Verb::ApplyFn apply);
Verb driver_verb(const char* name, const char* usage, const char* help, Verb::DriverParseFn parse);

// The whole table, in the order `--commands`, the help overlay and README list it.
const std::vector<const Verb*>& verb_table();
const Verb* find_verb(std::string_view name);
// `--commands`: one line a verb, "name usage  help".
std::string verb_listing();

// One script line: a blank or comment line gives neither; an error gives its problem.
struct ParsedLine {
  std::variant<std::monostate, Command, DriverAction> what;
  std::string error;  // without file or line
  const Command* command() const { return std::get_if<Command>(&what); }
  const DriverAction* action() const { return std::get_if<DriverAction>(&what); }
};
ParsedLine parse_line(std::string_view line, std::optional<Mode> mode = std::nullopt);

// The mode rule, the one place it is checked: why `c` may not run in `mode`, or "" when it may.
std::string mode_problem(const Command& c, Mode mode);
// The mode after `c` runs in `current`.
Mode mode_after(const Command& c, Mode current);

// Runs a command. A command that moves the orientation first ends a running animation (a key
// press skips to its end). Returns the problem (mode_problem(), or the verb's own check) and
// changes nothing when there is one.
std::string apply(DemoState& s, const Command& c);
// What the verb says about the setting it changed ("frame: local - used by quaternion and
// matrix modes"), or "" for a verb that says nothing.
std::string feedback(const DemoState& s, const Command& c);

// Caps that keep a typo from hanging the demo or the CI job.
constexpr std::uint64_t kMaxRepeat = 100'000'000;
constexpr double kMaxDegrees = 1e6;
constexpr int kMinExaggerateBits = 4;
constexpr int kMaxExaggerateBits = 23;
constexpr double kMaxSeconds = 600.0;
constexpr float kMinHudScale = 0.5f, kMaxHudScale = 2.5f, kHudScaleStep = 1.15f;
constexpr double kMinViewDistance = 1.5, kMaxViewDistance = 30.0;

}  // namespace gd
