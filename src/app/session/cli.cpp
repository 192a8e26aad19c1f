#include "app/session/cli.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace gd {

namespace {

bool parse_side(const std::string& s, int& out) {
  if (s.empty() || s.size() > 6) return false;
  long v = 0;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    v = v * 10 + (c - '0');
  }
  out = static_cast<int>(v);
  return true;
}

bool parse_seconds(const std::string& s, double& out) {
  if (s.empty() || s.size() > 12) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(out);
}

}  // namespace

std::string parse_size(const std::string& v, int& width, int& height) {
  const size_t x = v.find('x');
  int w = 0, h = 0;
  if (x == std::string::npos || !parse_side(v.substr(0, x), w) || !parse_side(v.substr(x + 1), h))
    return "'" + v + "': expected WIDTHxHEIGHT, e.g. 1280x720";
  if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide)
    return "'" + v + "': each side must be from 1 to " + std::to_string(kMaxImageSide) + " pixels";
  width = w;
  height = h;
  return {};
}

namespace {

CliResult fail(std::string e) { return {std::nullopt, std::move(e)}; }

// The options of --record; "" when fine, else the error.
std::string parse_record_option(const std::string& a, const std::vector<std::string>& args,
                                size_t& i, Options& o) {
  const bool has_value = i + 1 < args.size() && !args[i + 1].empty();
  if (!has_value)
    return a == "--record" ? "--record needs a file name: OUT.mp4, OUT.webm, OUT.gif or DIR/"
                           : a + " needs a value";
  const std::string v = args[++i];
  if (a == "--record") {
    o.record = v;
  } else if (a == "--fps") {
    if (!parse_side(v, o.fps) || o.fps < 1 || o.fps > kMaxRecordFps)
      return "--fps '" + v + "': expected a whole number of frames a second from 1 to " +
             std::to_string(kMaxRecordFps);
    o.fps_given = true;
  } else {
    if (!parse_seconds(v, o.step_hold) || o.step_hold < 0 || o.step_hold > kMaxStepHoldSeconds)
      return "--step-hold '" + v + "': expected seconds from 0 to " +
             std::to_string(static_cast<int>(kMaxStepHoldSeconds));
    o.step_hold_given = true;
  }
  return {};
}

}  // namespace

std::string help_text() {
  return R"(gimbal-demo: Euler gimbals, gimbal lock, quaternions and matrix drift, for teaching.

Usage:
  gimbal-demo [--model FILE] [--script FILE]                 open the viewer window
  gimbal-demo --headless --out FILE.png [--backend B] [--size WxH] [--model FILE] [--script FILE]
  gimbal-demo --headless --record OUT [--fps N] [--step-hold S] [--size WxH] [--script FILE] ...
  gimbal-demo --headless --batch LIST [--out-dir DIR] [--print-state] [--print-layout] ...
  gimbal-demo --script FILE --print-state                    run a script, print the state as JSON
  gimbal-demo [--headless] --print-layout [--size WxH] [--script FILE]   print the layout as JSON

Options:
  --headless         render without a window (EGL or OSMesa) and write PNG files
  --out FILE.png     headless: the image of the final state (screenshot lines in the script
                     write further images)
  --record OUT       headless: play the script in scene time and record it to OUT.mp4 (H.264),
                     OUT.webm (VP9), OUT.gif, or DIR/ (numbered PNGs); waits and animations
                     take their time, the final state holds 2 s
  --fps N            --record: frames a second, 1 to 240 [30]
  --step-hold S      --record: seconds each `step` of the script holds, 0 to 60 [1.5]
  --batch LIST       headless: render many scripts in one process, each from the default
                     state, as one-shot renders do. LIST is a folder (every *.txt in name order,
                     to --out-dir DIR as NAME.png), a list file of `SCRIPT OUT.png [WxH] [--model
                     FILE]` (# comments; relative paths from the list's folder, OUT from
                     --out-dir when given), or - (that list on standard input). A failing
                     script prints FILE:LINE: problem and the batch goes on; the last line is
                     `N rendered, M failed`; exit 0 only if none failed
  --out-dir DIR      --batch: the folder for the images (made if missing)
  --time-limit S     --batch: seconds one script may run before it fails [60]
  --backend B        headless context: auto (EGL, then OSMesa), egl or osmesa [auto]
  --size WxH         image or window size in pixels, 1 to 8192 each [1280x720]
  --model FILE       a glTF 2.0 model (.gltf or .glb) instead of the bundled aircraft
  --script FILE      a scenario script: one command per line, see README.md
  --scene N          instead of --script: bundled lecture scene N, as the number key N plays
                     it in the window (headless and --print-state: its final state)
  --print-state      run --script without any GL context and print one JSON object
                     (--batch: write it to NAME.json beside each NAME.png)
  --print-layout     run --script (if any) and print where everything goes at --size, as JSON:
                     panels and items, pixel rectangles [left, top, right, bottom] (--batch:
                     to NAME.json; with --print-state too, {"state": ..., "layout": ...})
  --commands         list the script commands, one a line: name, arguments, what it does
  --version          print the version
  -h, --help         print this help

In the window, H or F1 lists the keys; 1 to 9 play the lecture scenes.

Data: the aircraft and the lecture scenes (aircraft.glb, scenes/*.txt) are read from
<program folder>/../share/gimbal-demo/, or from $GIMBAL_ASSET_DIR when that is set.

Exit status: 0 success, 1 a file, model, script or context problem (or no display for the
window), 2 bad command line.
)";
}

CliResult parse_cli(const std::vector<std::string>& args) {
  Options o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&](std::string& dst) -> bool {
      if (i + 1 >= args.size() || args[i + 1].empty()) return false;
      dst = args[++i];
      return true;
    };
    if (a == "-h" || a == "--help") {
      o.help = true;
    } else if (a == "--version") {
      o.version = true;
    } else if (a == "--commands") {
      o.commands = true;
    } else if (a == "--key-table") {
      o.key_table = true;
    } else if (a == "--print-state") {
      o.print_state = true;
    } else if (a == "--print-layout") {
      o.print_layout = true;
    } else if (a == "--headless") {
      o.headless = true;
    } else if (a == "--backend") {
      if (!value(o.backend)) return fail("--backend needs a value: auto, egl or osmesa");
      if (o.backend != "auto" && o.backend != "egl" && o.backend != "osmesa")
        return fail("--backend '" + o.backend + "': expected auto, egl or osmesa");
    } else if (a == "--size") {
      std::string v;
      if (!value(v)) return fail("--size needs a value like 1280x720");
      if (std::string e = parse_size(v, o.width, o.height); !e.empty()) return fail("--size " + e);
      o.size_given = true;
    } else if (a == "--model") {
      if (!value(o.model)) return fail("--model needs a file name");
    } else if (a == "--script") {
      if (!value(o.script)) return fail("--script needs a file name");
    } else if (a == "--scene") {
      std::string v;
      if (!value(v)) return fail("--scene needs a lecture scene number");
      if (v.size() > 3 || !parse_side(v, o.scene) || o.scene < 1 || o.scene > kMaxSceneNumber)
        return fail("--scene '" + v + "': expected a lecture scene number from 1 to " +
                    std::to_string(kMaxSceneNumber));
    } else if (a == "--out") {
      if (!value(o.out)) return fail("--out needs a file name");
    } else if (a == "--batch") {
      if (!value(o.batch)) return fail("--batch needs a folder of scripts, a list file or -");
    } else if (a == "--out-dir") {
      if (!value(o.out_dir)) return fail("--out-dir needs a folder");
    } else if (a == "--time-limit") {
      std::string v;
      if (!value(v)) return fail("--time-limit needs seconds");
      if (!parse_seconds(v, o.time_limit) || o.time_limit <= 0 ||
          o.time_limit > kMaxTimeLimitSeconds)
        return fail("--time-limit '" + v + "': expected seconds above 0, up to " +
                    std::to_string(static_cast<int>(kMaxTimeLimitSeconds)));
      o.time_limit_given = true;
    } else if (a == "--record" || a == "--fps" || a == "--step-hold") {
      if (std::string e = parse_record_option(a, args, i, o); !e.empty()) return fail(e);
    } else {
      return fail("unknown option '" + a + "' (see --help)");
    }
  }
  if (o.help || o.version || o.commands || o.key_table) return {o, {}};
  if (o.scene && !o.script.empty()) return fail("--scene and --script do not go together");
  if (!o.batch.empty()) {
    if (!o.headless) return fail("--batch is for --headless");
    if (!o.script.empty() || o.scene || !o.out.empty() || !o.record.empty())
      return fail(
          "--batch takes its scripts and images from the list: no --script, --scene, "
          "--out or --record");
    return {o, {}};
  }
  if (!o.out_dir.empty()) return fail("--out-dir is for --batch");
  if (o.time_limit_given) return fail("--time-limit is for --batch");
  if (o.print_state && o.script.empty() && !o.scene)
    return fail("--print-state needs --script FILE (or --scene N)");
  if (o.print_state && o.headless) return fail("--print-state and --headless do not go together");
  if (o.print_layout && (o.print_state || !o.out.empty() || !o.record.empty()))
    return fail("--print-layout goes with --size and --script only");
  if (o.headless && o.out.empty() && o.record.empty() && !o.print_layout)
    return fail("--headless needs --out FILE.png or --record FILE");
  if (!o.record.empty() && !o.headless) return fail("--record is for --headless");
  if (!o.record.empty() && !o.out.empty())
    return fail("--out and --record do not go together (the recording ends on the --out image)");
  if (o.record.empty() && (o.fps_given || o.step_hold_given))
    return fail(std::string(o.fps_given ? "--fps" : "--step-hold") + " is for --record");
  if (!o.out.empty() && !o.headless) return fail("--out is for --headless");
  if (!o.out.empty() && (o.out.size() < 5 || o.out.substr(o.out.size() - 4) != ".png"))
    return fail("--out '" + o.out + "': the file name must end in .png");
  return {o, {}};
}

}  // namespace gd
