// Command-line options. Parsing is separate from main so that tests can check every error.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace gd {

struct Options {
  bool help = false;
  bool version = false;
  bool commands = false;  // list the script commands
  bool key_table = false;  // list the key bindings (not in --help: for tests)
  bool print_state = false;
  bool headless = false;
  std::string backend = "auto";  // auto|egl|osmesa
  int width = 1280;
  int height = 720;
  bool size_given = false;
  std::string model;   // empty: the bundled aircraft
  std::string script;  // empty: the default scene
  std::string out;     // headless PNG
};

constexpr int kMaxImageSide = 8192;

struct CliResult {
  std::optional<Options> options;
  std::string error;  // one line, when options is empty
};

CliResult parse_cli(const std::vector<std::string>& args);  // args without argv[0]
std::string help_text();

}  // namespace gd
