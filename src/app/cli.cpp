#include "app/cli.h"

#include <cctype>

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

CliResult fail(std::string e) { return {std::nullopt, std::move(e)}; }

}  // namespace

std::string help_text() {
  return R"(gimbal-demo: Euler gimbals, gimbal lock, quaternions and matrix drift, for teaching.

Usage:
  gimbal-demo [--model FILE] [--script FILE]                 open the viewer window
  gimbal-demo --headless --out FILE.png [--backend B] [--size WxH] [--model FILE] [--script FILE]
  gimbal-demo --script FILE --print-state                    run a script, print the state as JSON

Options:
  --headless         render without a window (EGL or OSMesa) and write PNG files
  --out FILE.png     headless: the image of the final state (screenshot lines in the script
                     write further images)
  --backend B        headless context: auto (EGL, then OSMesa), egl or osmesa [auto]
  --size WxH         image or window size in pixels, 1 to 8192 each [1280x720]
  --model FILE       a glTF 2.0 model (.gltf or .glb) instead of the bundled aircraft
  --script FILE      a scenario script: one command per line, see README.md
  --print-state      run --script without any GL context and print one JSON object
  --commands         list the script commands, one a line: name, arguments, what it does
  --version          print the version
  -h, --help         print this help

In the window, H or F1 lists the keys; 1 to 9 play the lecture scenes in assets/scenes/.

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
    } else if (a == "--headless") {
      o.headless = true;
    } else if (a == "--backend") {
      if (!value(o.backend)) return fail("--backend needs a value: auto, egl or osmesa");
      if (o.backend != "auto" && o.backend != "egl" && o.backend != "osmesa")
        return fail("--backend '" + o.backend + "': expected auto, egl or osmesa");
    } else if (a == "--size") {
      std::string v;
      if (!value(v)) return fail("--size needs a value like 1280x720");
      const size_t x = v.find('x');
      int w = 0, h = 0;
      if (x == std::string::npos || !parse_side(v.substr(0, x), w) ||
          !parse_side(v.substr(x + 1), h))
        return fail("--size '" + v + "': expected WIDTHxHEIGHT, e.g. 1280x720");
      if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide)
        return fail("--size '" + v + "': each side must be from 1 to " +
                    std::to_string(kMaxImageSide) + " pixels");
      o.width = w;
      o.height = h;
      o.size_given = true;
    } else if (a == "--model") {
      if (!value(o.model)) return fail("--model needs a file name");
    } else if (a == "--script") {
      if (!value(o.script)) return fail("--script needs a file name");
    } else if (a == "--out") {
      if (!value(o.out)) return fail("--out needs a file name");
    } else {
      return fail("unknown option '" + a + "' (see --help)");
    }
  }
  if (o.help || o.version || o.commands || o.key_table) return {o, {}};
  if (o.print_state && o.script.empty()) return fail("--print-state needs --script FILE");
  if (o.print_state && o.headless) return fail("--print-state and --headless do not go together");
  if (o.headless && o.out.empty()) return fail("--headless needs --out FILE.png");
  if (!o.out.empty() && !o.headless) return fail("--out is for --headless");
  if (!o.out.empty() && (o.out.size() < 5 || o.out.substr(o.out.size() - 4) != ".png"))
    return fail("--out '" + o.out + "': the file name must end in .png");
  return {o, {}};
}

}  // namespace gd
