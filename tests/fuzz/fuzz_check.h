// A failed property in a fuzz target: print what broke and abort, so that libFuzzer (or the replay
// program) reports the input as a crash and keeps it.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace gd::fuzz {

[[noreturn]] inline void broken(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz property broken: %s: %s\n", what, detail.c_str());
  std::abort();
}

// A message meant for one line of stderr: no line breaks and no other control characters
// (a terminal escape in a file name or a script word must not reach the terminal raw).
inline bool is_one_clean_line(const std::string& s) {
  if (s.empty()) return false;
  for (unsigned char c : s) {
    if (c < 0x20 || c == 0x7f) return false;
  }
  return true;
}

}  // namespace gd::fuzz
