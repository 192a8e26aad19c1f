#include "app/script.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace gd {

namespace {
// A script is a hand-written text file; this bound keeps a wrong file (a model, a video) from
// being read whole into memory.
constexpr std::streamoff kMaxScriptBytes = 4 << 20;
}  // namespace

int Script::screenshots() const {
  int n = 0;
  for (const ScriptLine& l : lines) n += l.command.kind == CommandKind::Screenshot;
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
    if (line.find('\0') != std::string::npos)
      throw ScriptError(name + ":" + std::to_string(number) + ": not a text file (NUL byte)");
    ParseResult r = parse_command(line);
    if (!r.error.empty()) throw ScriptError(name + ":" + std::to_string(number) + ": " + r.error);
    if (!r.command) continue;
    if (const std::string p = mode_problem(*r.command, mode); !p.empty())
      throw ScriptError(name + ":" + std::to_string(number) + ": " + p);
    if (r.command->kind == CommandKind::Mode) mode = r.command->mode;
    script.lines.push_back({number, std::move(*r.command)});
  }
  return script;
}

Script load_script(const std::string& path, Mode start_mode) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ScriptError(path + ": cannot read script file: it is a folder");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw ScriptError(path + ": cannot open script file");
  f.seekg(0, std::ios::end);
  const std::streamoff size = f.tellg();
  if (size < 0) throw ScriptError(path + ": cannot read script file (is it a folder?)");
  if (size > kMaxScriptBytes) throw ScriptError(path + ": script file is larger than 4 MiB");
  f.seekg(0);
  std::string text(static_cast<size_t>(size), '\0');
  if (!f.read(text.data(), size)) throw ScriptError(path + ": cannot read script file");
  return parse_script(text, path, start_mode);
}

void run_script(const Script& script, DemoState& state, const ScreenshotFn& on_screenshot) {
  for (const ScriptLine& l : script.lines) {
    if (l.command.kind == CommandKind::Screenshot) {
      if (!on_screenshot)
        throw ScriptError(script.name + ":" + std::to_string(l.line) +
                          ": 'screenshot' needs a renderer (run with --headless or in the window)");
      on_screenshot(state, l.command.text);
      continue;
    }
    apply(state, l.command);
  }
}

}  // namespace gd
