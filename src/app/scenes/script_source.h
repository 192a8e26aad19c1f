// Where a script's text comes from: a regular file, a pipe (`<(...)`, a FIFO), a device, or
// standard input (`-`). Every kind is read with the same caps, so that `--script /dev/zero` or a
// video file is refused quickly instead of being read without end.
#pragma once

#include <string>

namespace gd {

// The name `-` reads standard input; messages call it this.
constexpr const char* kStdinName = "<stdin>";

struct ScriptSource {
  std::string name;  // for messages: the path, or kStdinName
  std::string text;  // whole, or cut after the first chunk holding a NUL byte (the parser names
                     // that line)
};

// Reads the script at `path` ("-": standard input). Throws ScriptError (app/scenes/script.h),
// naming the file: it cannot be opened, is a folder, is larger than kMaxScriptBytes, or a read
// fails.
ScriptSource read_script_source(const std::string& path);

// A script is a hand-written text file; this bound keeps a wrong file from being read whole.
constexpr long long kMaxScriptBytes = 4 << 20;

}  // namespace gd
