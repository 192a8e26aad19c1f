// Command-line options. Parsing is separate from main so that tests can check every error.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace gd {

struct Options {
  bool help = false;
  bool version = false;
  bool commands = false;   // list the script commands
  bool key_table = false;  // list the key bindings (not in --help: for tests)
  bool print_state = false;
  bool print_layout = false;
  bool headless = false;
  std::string backend = "auto";  // auto|egl|osmesa
  int width = 1280;
  int height = 720;
  bool size_given = false;
  std::string model;   // empty: the bundled aircraft
  std::string script;  // empty: the default scene
  int scene = 0;       // --scene N: the bundled lecture scene N (1-based) as the script; 0: none
  std::string out;     // headless PNG
  std::string record;  // headless video: OUT.mp4, OUT.webm, OUT.gif, or DIR/ for numbered PNGs
  int fps = 30;        // --record frames a second
  double step_hold = 1.5;  // --record: seconds each `step` of the script holds
  bool fps_given = false;
  bool step_hold_given = false;
  std::string batch;    // headless: a folder of scripts, a list file, or "-" (the list on stdin)
  std::string out_dir;  // --batch: where the images go
  double time_limit = 60.0;  // --batch: seconds one script may run before it counts as failed
  bool time_limit_given = false;
};

constexpr int kMaxImageSide = 8192;
constexpr int kMaxSceneNumber = 999;
constexpr int kMaxRecordFps = 240;
constexpr double kMaxStepHoldSeconds = 60.0;
constexpr double kMaxTimeLimitSeconds = 3600.0;

// "WxH" with each side from 1 to kMaxImageSide: "" and the sides set, else the problem (for the
// command line and for --batch lists alike), e.g. "'0x5': each side must be from 1 to 8192 pixels".
std::string parse_size(const std::string& text, int& width, int& height);

struct CliResult {
  std::optional<Options> options;
  std::string error;  // one line, when options is empty
};

CliResult parse_cli(const std::vector<std::string>& args);  // args without argv[0]
std::string help_text();

}  // namespace gd
