// Scenario scripts: one command per line, '#' comments. A script is checked whole before any
// of it runs, so a bad line changes nothing.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <variant>

#include "app/verbs/command.h"

namespace gd {

// what() is one line: "FILE:LINE: problem" (or "FILE: problem" when the file cannot be read).
class ScriptError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ScriptLine {
  int line = 0;
  std::variant<Command, DriverAction> what;
  const Command* command() const { return std::get_if<Command>(&what); }
  const DriverAction* action() const { return std::get_if<DriverAction>(&what); }
};

struct Script {
  std::string name;  // file name, for messages
  std::vector<ScriptLine> lines;
  int screenshots() const;
};

// Parses text and checks every command against the mode it will run in, starting from
// `start_mode`. Throws ScriptError for the first bad line.
Script parse_script(const std::string& text, const std::string& name, Mode start_mode);
// `path` may be a file, a pipe or `-` (standard input), read with the caps of
// app/scenes/script_source.h.
Script load_script(const std::string& path, Mode start_mode);

// Runs a parsed script to its end, as headless does: waits and steps pass at once and every
// animation runs all its ticks (app/scenes/player.h plays one over time). on_screenshot is called
// for each screenshot line with the state as it is at that line; a screenshot line with no callback
// is an error, since its image would be lost.
// With time_limit_s > 0 a script still running after that many seconds (of the clock, checked
// between lines and between the ticks of an animation) stops with a ScriptError at its line.
using ScreenshotFn = std::function<void(const DemoState&, const std::string& path)>;
void run_script(const Script& script, DemoState& state, const ScreenshotFn& on_screenshot,
                double time_limit_s = 0);

}  // namespace gd
