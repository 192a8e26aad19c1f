#include "app/scenes/script.h"

#include <limits>
#include <sstream>

#include "app/scenes/player.h"
#include "app/scenes/script_source.h"

namespace gd {

int Script::screenshots() const {
  int n = 0;
  for (const ScriptLine& l : lines)
    n += l.action() && l.action()->kind == DriverAction::Kind::Screenshot;
  return n;
}

Script parse_script(const std::string& text, const std::string& name, Mode start_mode) {
  Script script;
  script.name = name;
  Mode mode = start_mode;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = name + ":" + std::to_string(number) + ": ";
    if (line.find('\0') != std::string::npos)
      throw ScriptError(where + "not a text file (NUL byte)");
    ParsedLine r = parse_line(line, mode);
    if (!r.error.empty()) throw ScriptError(where + r.error);
    if (const Command* c = r.command()) {
      if (const std::string p = mode_problem(*c, mode); !p.empty()) throw ScriptError(where + p);
      mode = mode_after(*c, mode);
      script.lines.push_back({number, *c});
    } else if (const DriverAction* a = r.action()) {
      script.lines.push_back({number, *a});
    }
  }
  return script;
}

Script load_script(const std::string& path, Mode start_mode) {
  const ScriptSource src = read_script_source(path);
  return parse_script(src.text, src.name, start_mode);
}

void run_script(const Script& script, DemoState& state, const ScreenshotFn& on_screenshot,
                double time_limit_s) {
  // All the time it needs, and every step taken at once: the final state of the scene.
  Player player(script);
  if (time_limit_s > 0) player.set_time_limit(time_limit_s);
  while (!player.finished(state)) {
    player.run(state, std::numeric_limits<long long>::max(), on_screenshot);
    if (player.paused_at_step()) player.skip(state);
  }
}

}  // namespace gd
