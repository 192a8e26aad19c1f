// Fuzz target for scenario scripts: the bytes are a script file. parse_script runs from each start
// mode; a script that parses is then run as headless runs it (run_script, screenshots drawn by no
// one) when its work is small, and the state is turned into its JSON and its frames (HUD text,
// rings, camera) as --print-state and the renderer would. Properties checked beyond "no crash":
//   - the only exception from parsing is gd::ScriptError, one clean line "fuzz.txt:LINE: problem";
//   - the state after a run gives valid JSON (no NaN or infinity printed).
#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "app/scenes/animation.h"
#include "app/scenes/script.h"
#include "app/screen/frame_builder.h"
#include "app/state/state.h"
#include "fuzz_check.h"

namespace {

const std::string kName = "fuzz.txt";

// The message must be "fuzz.txt:N: problem" with N a line number >= 1.
void check_script_error(const std::string& what) {
  using gd::fuzz::broken;
  if (!gd::fuzz::is_one_clean_line(what)) broken("ScriptError must be one clean line", what);
  if (what.rfind(kName + ":", 0) != 0) broken("ScriptError must start with the name", what);
  std::size_t i = kName.size() + 1, digits = 0;
  while (i < what.size() && what[i] >= '0' && what[i] <= '9') ++i, ++digits;
  if (digits == 0 || what[kName.size() + 1] == '0' || what.compare(i, 2, ": ") != 0 ||
      what.size() <= i + 2)
    broken("ScriptError must be \"FILE:LINE: problem\"", what);
}

// Steps the script would take if run: rotations (repeat counts) and animation ticks. Keeps the
// target fast; the caps themselves (kMaxRepeat, kMaxSeconds) are the parser's business.
std::uint64_t work(const gd::Script& s) {
  std::uint64_t n = 0;
  for (const gd::ScriptLine& l : s.lines) {
    const gd::Command* c = l.command();
    if (!c) {
      n += 1;
      continue;
    }
    n += 1 + (c->inner ? c->inner->count : c->count);
    if (c->seconds > 0) n += static_cast<std::uint64_t>(gd::ticks_for(c->seconds));
  }
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 16 * 1024) return -1;  // scripts are short; longer inputs only slow the search
  const std::string text(reinterpret_cast<const char*>(data), size);
  gd::Script script;
  bool parsed = false;
  for (gd::Mode start :
       {gd::Mode::Euler, gd::Mode::Quaternion, gd::Mode::Matrix, gd::Mode::Split}) {
    try {
      gd::Script s = gd::parse_script(text, kName, start);
      if (start == gd::Mode::Euler) {  // the mode a run starts in (DemoState{}.mode)
        script = std::move(s);
        parsed = true;
      }
    } catch (const gd::ScriptError& e) {
      check_script_error(e.what());
    }
  }
  if (!parsed || work(script) > 200'000) return 0;

  gd::DemoState state;
  int shots = 0;
  try {
    gd::run_script(script, state, [&](const gd::DemoState& s, const std::string&) {
      ++shots;
      (void)gd::build_frames(s, *gd::hud_font(), 320, 180);
    });
  } catch (const gd::ScriptError& e) {
    check_script_error(e.what());  // a run-time mode problem: still a proper message
    return 0;
  }
  const std::string json = gd::state_json(state);
  if (!nlohmann::json::accept(json)) gd::fuzz::broken("state_json is not valid JSON", json);
  gd::Overlay overlay;
  overlay.scenes = {"one", "two"};
  overlay.status = {"scene 1/2", "step 1 of 3"};
  (void)gd::build_frames(state, *gd::hud_font(), 640, 360, overlay);
  (void)gd::build_frames(state, *gd::hud_font(), 1, 8192, overlay);
  return 0;
}
