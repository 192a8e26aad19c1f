// Test helpers shared by the app tests: a script's text run whole from a state, and the message
// a bad script stops with.
#pragma once

#include <string>

#include "app/scenes/script.h"
#include "app/state/state.h"

namespace gd {

inline DemoState run(const std::string& text, DemoState s = {}) {
  run_script(parse_script(text, "t.txt", s.mode), s, nullptr);
  return s;
}

// "" when the script runs.
inline std::string error_of(const std::string& text) {
  try {
    run(text);
  } catch (const ScriptError& e) {
    return e.what();
  }
  return "";
}

}  // namespace gd
