#include "app/commands.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "core/angles.h"

namespace gd {

namespace {

std::vector<std::string_view> split_words(std::string_view s) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
    size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t' && s[j] != '\r') ++j;
    if (j > i) words.push_back(s.substr(i, j - i));
    i = j;
  }
  return words;
}

// Control characters (a stray ESC or form feed in a script word) are shown as \xNN, so that an
// error message stays one printable line on the terminal.
std::string quoted(std::string_view w) {
  static const char hex[] = "0123456789abcdef";
  std::string s = "'";
  for (const char ch : w) {
    const auto u = static_cast<unsigned char>(ch);
    if (u < 0x20 || u == 0x7f) {
      s += "\\x";
      s += hex[u >> 4];
      s += hex[u & 15];
    } else {
      s += ch;
    }
  }
  return s + "'";
}

// A finite decimal number, the whole word, |v| <= limit.
std::optional<double> parse_number(std::string_view w, double limit) {
  const std::string s(w);
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v) || std::fabs(v) > limit)
    return std::nullopt;
  // strtod also reads hex floats and "inf"/"nan"; a script only needs plain decimals.
  for (char ch : s) {
    if (!(std::isdigit(static_cast<unsigned char>(ch)) || ch == '-' || ch == '+' || ch == '.' ||
          ch == 'e' || ch == 'E'))
      return std::nullopt;
  }
  return v;
}

std::optional<std::uint64_t> parse_count(std::string_view w) {
  if (w.empty() || w.size() > 12) return std::nullopt;
  std::uint64_t n = 0;
  for (char ch : w) {
    if (!std::isdigit(static_cast<unsigned char>(ch))) return std::nullopt;
    n = n * 10 + static_cast<std::uint64_t>(ch - '0');
  }
  return n;
}

std::optional<bool> parse_on_off(std::string_view w) {
  if (w == "on") return true;
  if (w == "off") return false;
  return std::nullopt;
}

ParseResult fail(std::string message) { return {std::nullopt, std::move(message)}; }
ParseResult ok(Command c) { return {std::move(c), {}}; }

std::string expect_args(std::string_view name, size_t want, size_t got, std::string_view usage) {
  if (want == got) return {};
  return "'" + std::string(name) + "' takes " + std::to_string(want) + " argument" +
         (want == 1 ? "" : "s") + " (" + std::string(usage) + "), got " + std::to_string(got);
}

ParseResult parse_degrees(Command c, std::string_view word) {
  const auto d = parse_number(word, kMaxDegrees);
  if (!d) return fail("bad angle " + quoted(word) + ": expected degrees, a number up to 1e6");
  c.degrees = *d;
  return ok(std::move(c));
}

ParseResult parse_rotate(Command c, const std::vector<std::string_view>& w, size_t at) {
  // w[at] == "rotate"
  if (auto e = expect_args("rotate", 2, w.size() - at - 1, "rotate x|y|z DEGREES"); !e.empty())
    return fail(e);
  const std::string_view ax = w[at + 1];
  if (ax.size() != 1 || !parse_axis(ax[0]) || (ax[0] >= 'A' && ax[0] <= 'Z'))
    return fail("bad axis " + quoted(ax) + ": expected x, y or z");
  c.kind = CommandKind::Rotate;
  c.axis = *parse_axis(ax[0]);
  return parse_degrees(std::move(c), w[at + 2]);
}


std::string trimmed(std::string_view rest) {
  while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.remove_prefix(1);
  while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\t' || rest.back() == '\r'))
    rest.remove_suffix(1);
  return std::string(rest);
}

// The rest of the line after the command word, trimmed (caption and ghost labels).
std::string rest_of_line(std::string_view line, std::string_view word) {
  return trimmed(line.substr(line.find(word) + word.size()));
}

ParseResult parse_seconds(Command c, std::string_view word, std::string_view what) {
  const auto d = parse_number(word, kMaxSeconds);
  if (!d || *d <= 0.0)
    return fail("bad duration " + quoted(word) + " for '" + std::string(what) +
                "': expected seconds, more than 0 and up to 600");
  c.seconds = *d;
  return ok(std::move(c));
}

// Commands added with the viewer (keys, presets, animation). Returns an empty result for a name
// it does not know.
ParseResult parse_viewer_command(Command c, const std::vector<std::string_view>& w,
                                 std::string_view line) {
  const std::string_view name = w[0];
  const size_t nargs = w.size() - 1;
  if (name == "nudge") {
    if (auto e = expect_args(name, 2, nargs, "nudge x|y|z DEGREES"); !e.empty()) return fail(e);
    const std::string_view ax = w[1];
    if (ax.size() != 1 || !parse_axis(ax[0]) || (ax[0] >= 'A' && ax[0] <= 'Z'))
      return fail("bad axis " + quoted(ax) + ": expected x, y or z");
    c.kind = CommandKind::Nudge;
    c.axis = *parse_axis(ax[0]);
    return parse_degrees(std::move(c), w[2]);
  }
  if (name == "help" || name == "trail" || name == "follow") {
    const bool trail = name == "trail", help = name == "help";
    const std::string choices = trail ? "on|off|toggle|clear" : "on|off|toggle";
    if (auto e = expect_args(name, 1, nargs, std::string(name) + " " + choices); !e.empty())
      return fail(e);
    c.kind = trail ? CommandKind::Trail : help ? CommandKind::Help : CommandKind::Follow;
    if (w[1] == "toggle") {
      c.op = SwitchOp::Toggle;
      return ok(c);
    }
    if (trail && w[1] == "clear") {
      c.op = SwitchOp::Now;
      return ok(c);
    }
    const auto b = parse_on_off(w[1]);
    if (!b) return fail("bad switch " + quoted(w[1]) + ": expected " + choices);
    c.on = *b;
    return ok(c);
  }
  if (name == "orbit") {
    if (auto e = expect_args(name, 2, nargs, "orbit DYAW DPITCH in degrees"); !e.empty())
      return fail(e);
    const auto yaw = parse_number(w[1], 360.0), pitch = parse_number(w[2], 180.0);
    if (!yaw) return fail("bad orbit yaw " + quoted(w[1]) + ": expected degrees from -360 to 360");
    if (!pitch)
      return fail("bad orbit pitch " + quoted(w[2]) + ": expected degrees from -180 to 180");
    c.kind = CommandKind::Orbit;
    c.camera = {*yaw, *pitch, 0.0};
    return ok(c);
  }
  if (name == "zoom") {
    if (auto e = expect_args(name, 1, nargs, "zoom FACTOR"); !e.empty()) return fail(e);
    const auto f = parse_number(w[1], 10.0);
    if (!f || *f < 0.1)
      return fail("bad zoom " + quoted(w[1]) + ": expected a distance factor from 0.1 to 10");
    c.kind = CommandKind::Zoom;
    c.factor = *f;
    return ok(c);
  }
  if (name == "ghost") {
    c.kind = CommandKind::Ghost;
    c.text = rest_of_line(line, "ghost");
    if (c.text == "clear") {
      c.op = SwitchOp::Now;
      c.text.clear();
    } else if (nargs >= 1 && w[1] == "at") {
      if (nargs < 4) return fail("'ghost at' needs a place: ghost at X Y Z [LABEL]");
      for (int k = 0; k < 3; ++k) {
        const auto d = parse_number(w[static_cast<size_t>(k) + 2], 10.0);
        if (!d)
          return fail("bad ghost place " + quoted(w[static_cast<size_t>(k) + 2]) +
                      ": expected a number from -10 to 10");
        c.angles[k] = *d;
      }
      c.text = nargs > 4 ? trimmed(line.substr(static_cast<size_t>(w[5].data() - line.data())))
                         : std::string();
    }
    return ok(c);
  }
  if (name == "defaults" || name == "step") {
    if (auto e = expect_args(name, 0, nargs, std::string(name)); !e.empty()) return fail(e);
    c.kind = name == "step" ? CommandKind::Step : CommandKind::Defaults;
    return ok(c);
  }
  if (name == "wait") {
    if (auto e = expect_args(name, 1, nargs, "wait SECONDS"); !e.empty()) return fail(e);
    c.kind = CommandKind::Wait;
    return parse_seconds(std::move(c), w[1], "wait");
  }
  if (name == "interpolate") {
    if (auto e = expect_args(name, 4, nargs, "interpolate SECONDS OUTER MIDDLE INNER"); !e.empty())
      return fail(e);
    c.kind = CommandKind::Interpolate;
    for (int k = 0; k < 3; ++k) {
      const auto d = parse_number(w[k + 2], kMaxDegrees);
      if (!d)
        return fail("bad angle " + quoted(w[k + 2]) + ": expected degrees, a number up to 1e6");
      c.angles[k] = *d;
    }
    return parse_seconds(std::move(c), w[1], "interpolate");
  }
  if (name == "animate") {
    constexpr const char* usage =
        "animate SECONDS turn|nudge|rotate ... or animate SECONDS repeat N rotate ...";
    if (nargs < 2) return fail(std::string("'animate' needs a duration and a command: ") + usage);
    const std::string_view inner = w[2];
    if (inner != "turn" && inner != "nudge" && inner != "rotate" && inner != "repeat")
      return fail("'animate' spreads only turn, nudge, rotate and repeat over time, not " +
                  quoted(inner));
    // Parse the rest as a command of its own: the same checks and messages.
    const size_t at = static_cast<size_t>(inner.data() - line.data());
    ParseResult r = parse_command(line.substr(at));
    if (!r.command) return r;
    Command a = std::move(*r.command);
    a.inner = a.kind;
    a.kind = CommandKind::Animate;
    return parse_seconds(std::move(a), w[1], "animate");
  }
  return {};
}
}  // namespace

ParseResult parse_command(std::string_view line) {
  if (const size_t hash = line.find('#'); hash != std::string_view::npos)
    line = line.substr(0, hash);
  const std::vector<std::string_view> w = split_words(line);
  if (w.empty()) return {};
  const std::string_view name = w[0];
  const size_t nargs = w.size() - 1;
  Command c;

  if (name == "mode") {
    if (auto e = expect_args(name, 1, nargs, "mode euler|quaternion|matrix"); !e.empty())
      return fail(e);
    c.kind = CommandKind::Mode;
    if (w[1] == "euler") c.mode = Mode::Euler;
    else if (w[1] == "quaternion") c.mode = Mode::Quaternion;
    else if (w[1] == "matrix") c.mode = Mode::Matrix;
    else if (w[1] == "split") c.mode = Mode::Split;
    else if (w[1] == "next") c.step = 1;
    else if (w[1] == "previous") c.step = -1;
    else
      return fail("bad mode " + quoted(w[1]) +
                  ": expected euler, quaternion or matrix (or split, next, previous)");
    return ok(c);
  }
  if (name == "order") {
    if (auto e = expect_args(name, 1, nargs, "order XYZ|XZY|...|ZYZ"); !e.empty()) return fail(e);
    c.kind = CommandKind::Order;
    if (w[1] == "next" || w[1] == "previous") {
      c.step = w[1] == "next" ? 1 : -1;
      return ok(c);
    }
    const auto o = parse_order(w[1]);
    if (!o)
      return fail("bad order " + quoted(w[1]) +
                  ": expected one of XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ"
                  " (or next, previous)");
    c.order = *o;
    return ok(c);
  }
  if (name == "frame") {
    if (auto e = expect_args(name, 1, nargs, "frame global|local"); !e.empty()) return fail(e);
    c.kind = CommandKind::Frame;
    if (w[1] == "toggle") {
      c.op = SwitchOp::Toggle;
      return ok(c);
    }
    const auto f = parse_frame(w[1]);
    if (!f) return fail("bad frame " + quoted(w[1]) + ": expected global or local (or toggle)");
    c.frame = *f;
    return ok(c);
  }
  if (name == "euler") {
    if (auto e = expect_args(name, 3, nargs, "euler OUTER MIDDLE INNER in degrees"); !e.empty())
      return fail(e);
    c.kind = CommandKind::Euler;
    for (int k = 0; k < 3; ++k) {
      const auto d = parse_number(w[k + 1], kMaxDegrees);
      if (!d)
        return fail("bad angle " + quoted(w[k + 1]) + ": expected degrees, a number up to 1e6");
      c.angles[k] = *d;
    }
    return ok(c);
  }
  if (name == "turn") {
    if (auto e = expect_args(name, 2, nargs, "turn outer|middle|inner DEGREES"); !e.empty())
      return fail(e);
    c.kind = CommandKind::Turn;
    if (w[1] == "outer") c.gimbal = Gimbal::Outer;
    else if (w[1] == "middle") c.gimbal = Gimbal::Middle;
    else if (w[1] == "inner") c.gimbal = Gimbal::Inner;
    else return fail("bad gimbal " + quoted(w[1]) + ": expected outer, middle or inner");
    return parse_degrees(c, w[2]);
  }
  if (name == "rotate") return parse_rotate(c, w, 0);
  if (name == "repeat") {
    if (nargs < 1) return fail("'repeat' needs a count and a rotate command: repeat N rotate x 1");
    const auto n = parse_count(w[1]);
    if (!n || *n < 1 || *n > kMaxRepeat)
      return fail("bad repeat count " + quoted(w[1]) + ": expected a whole number from 1 to " +
                  std::to_string(kMaxRepeat));
    if (nargs < 2 || w[2] != "rotate")
      return fail("'repeat' repeats only 'rotate': repeat N rotate x|y|z DEGREES");
    c.repeat = *n;
    return parse_rotate(c, w, 2);
  }
  if (name == "renormalise" || name == "orthonormalise" || name == "hud") {
    if (auto e = expect_args(name, 1, nargs, "on|off"); !e.empty()) return fail(e);
    c.kind = name == "hud"           ? CommandKind::Hud
             : name == "renormalise" ? CommandKind::Renormalise
                                     : CommandKind::Orthonormalise;
    if (name == "hud" && (w[1] == "bigger" || w[1] == "smaller")) {
      c.kind = CommandKind::HudScale;
      c.step = w[1] == "bigger" ? 1 : -1;
      return ok(c);
    }
    if (name != "hud" && (w[1] == "toggle" || w[1] == "now")) {
      c.op = w[1] == "toggle" ? SwitchOp::Toggle : SwitchOp::Now;
      return ok(c);
    }
    const auto b = parse_on_off(w[1]);
    if (!b)
      return fail("bad switch " + quoted(w[1]) + ": expected on or off" +
                  (name == "hud" ? " (or bigger, smaller)" : " (or toggle, now)"));
    c.on = *b;
    return ok(c);
  }
  if (name == "exaggerate") {
    if (auto e = expect_args(name, 1, nargs, "exaggerate off|BITS"); !e.empty()) return fail(e);
    c.kind = CommandKind::Exaggerate;
    if (w[1] == "off") return ok(c);
    const auto n = parse_count(w[1]);
    if (!n || *n < static_cast<std::uint64_t>(kMinExaggerateBits) ||
        *n > static_cast<std::uint64_t>(kMaxExaggerateBits))
      return fail("bad mantissa bits " + quoted(w[1]) + ": expected off or " +
                  std::to_string(kMinExaggerateBits) + " to " + std::to_string(kMaxExaggerateBits));
    c.bits = static_cast<int>(*n);
    return ok(c);
  }
  if (name == "reset") {
    if (auto e = expect_args(name, 0, nargs, "reset"); !e.empty()) return fail(e);
    c.kind = CommandKind::Reset;
    return ok(c);
  }
  if (name == "view") {
    c.kind = CommandKind::View;
    if (nargs == 1) {
      const auto v = named_view(w[1]);
      if (!v) return fail("bad view " + quoted(w[1]) + ": expected front, side, top or three-quarter");
      c.camera = *v;
      return ok(c);
    }
    if (nargs != 3)
      return fail("'view' takes a name (front|side|top|three-quarter) or YAW PITCH DISTANCE");
    const auto yaw = parse_number(w[1], 360.0);
    const auto pitch = parse_number(w[2], 89.0);
    const auto dist = parse_number(w[3], 100.0);
    if (!yaw) return fail("bad view yaw " + quoted(w[1]) + ": expected degrees from -360 to 360");
    if (!pitch) return fail("bad view pitch " + quoted(w[2]) + ": expected degrees from -89 to 89");
    if (!dist || *dist < 1.0)
      return fail("bad view distance " + quoted(w[3]) + ": expected a number from 1 to 100");
    c.camera = {*yaw, *pitch, *dist};
    return ok(c);
  }
  if (name == "screenshot") {
    if (auto e = expect_args(name, 1, nargs, "screenshot NAME.png"); !e.empty()) return fail(e);
    const std::string_view p = w[1];
    if (p.size() < 5 || p.substr(p.size() - 4) != ".png")
      return fail("bad screenshot name " + quoted(p) + ": must end in .png");
    c.kind = CommandKind::Screenshot;
    c.text = std::string(p);
    return ok(c);
  }
  if (name == "caption") {
    c.kind = CommandKind::Caption;
    c.text = rest_of_line(line, "caption");
    return ok(c);
  }
  if (auto r = parse_viewer_command(c, w, line); r.command || !r.error.empty()) return r;
  return fail("unknown command " + quoted(name) +
              " (known: mode order frame euler turn rotate repeat renormalise orthonormalise "
              "exaggerate reset view screenshot hud caption nudge help orbit zoom trail ghost "
              "follow defaults animate interpolate wait step)");
}

std::string mode_problem(const Command& c, Mode mode) {
  if (c.kind == CommandKind::Animate) {
    Command inner = c;
    inner.kind = c.inner;
    return mode_problem(inner, mode);
  }
  if (c.kind == CommandKind::Rotate && mode == Mode::Euler)
    return "'rotate' accumulates in quaternion and matrix modes; the mode here is euler "
           "(use 'turn' or 'euler', or 'mode quaternion' first)";
  // Split keeps both: turn and euler set its stack, rotate its quaternion (and matrix).
  if ((c.kind == CommandKind::Turn || c.kind == CommandKind::Euler) && mode != Mode::Euler &&
      mode != Mode::Split)
    return "'" + std::string(c.kind == CommandKind::Turn ? "turn" : "euler") +
           "' sets the gimbal stack, which exists in euler mode; the mode here is " +
           mode_name(mode) + " (use 'mode euler' first)";
  return {};
}

Mode mode_after(const Command& c, Mode current) {
  if (c.kind == CommandKind::Defaults) return Mode::Euler;
  if (c.kind != CommandKind::Mode) return current;
  if (c.step == 0) return c.mode;
  constexpr int kModes = 4;  // euler, quaternion, matrix, split: the order M cycles through
  return static_cast<Mode>((static_cast<int>(current) + c.step + kModes) % kModes);
}

int ticks_for(double seconds) {
  return std::max(1, static_cast<int>(std::lround(seconds * kTicksPerSecond)));
}

std::optional<Gimbal> gimbal_for_axis(const EulerOrder& order, Axis axis) {
  // Inner first: in a proper Euler order (XYX) the axis named twice turns the inner gimbal, the
  // one that carries the aircraft directly.
  for (int k = 2; k >= 0; --k)
    if (order.axes[k] == axis) return static_cast<Gimbal>(k);
  return std::nullopt;
}

std::optional<Camera> named_view(std::string_view name) {
  if (name == "front") return Camera{0.0, 0.0, 4.2};
  if (name == "side") return Camera{90.0, 0.0, 4.2};
  if (name == "top") return Camera{180.0, 89.0, 4.2};  // from above, nose up the screen
  if (name == "three-quarter") return Camera{};
  return std::nullopt;
}

namespace {

bool moves_orientation(CommandKind k) {
  switch (k) {
    case CommandKind::Mode: case CommandKind::Order: case CommandKind::Euler:
    case CommandKind::Turn: case CommandKind::Rotate: case CommandKind::Renormalise:
    case CommandKind::Orthonormalise: case CommandKind::Exaggerate: case CommandKind::Reset:
    case CommandKind::Nudge: case CommandKind::Follow: case CommandKind::Defaults:
    case CommandKind::Animate: case CommandKind::Interpolate:
      return true;
    default:
      return false;
  }
}

// What a nudge turns in this state: the stack's gimbal about the axis (none if the order has no
// such gimbal), and whether the quaternion and matrix rotate.
struct NudgeTarget {
  bool stack = false;
  std::optional<Gimbal> gimbal;
  bool model = false;
};
NudgeTarget nudge_target(const DemoState& s, Axis axis) {
  NudgeTarget t;
  t.stack = s.mode == Mode::Euler || (s.mode == Mode::Split && !s.follow);
  if (t.stack) t.gimbal = gimbal_for_axis(s.order, axis);
  t.model = s.mode != Mode::Euler;
  return t;
}

std::string no_gimbal_note(const EulerOrder& o, Axis axis) {
  return std::string("order ") + o.name() + " has no " + axis_letter(axis) +
         " gimbal: nothing turns about " + axis_letter(axis);
}

void rotate_models(DemoState& s, Axis axis, double degrees, Frame frame, std::uint64_t times) {
  const glm::quat dq = axis_quat(axis, degrees);
  const glm::mat3 dr = axis_rotation(axis, degrees);
  for (std::uint64_t n = 0; n < times; ++n) {
    s.quat.rotate(dq, frame);
    s.matrix.rotate(dr, frame);
  }
}

glm::vec3 nose(const glm::mat3& r) { return r * glm::vec3(0.0f, 0.0f, kNoseTip); }

void push_point(std::vector<glm::vec3>& trail, const glm::vec3& p) {
  if (!trail.empty() && glm::distance(trail.back(), p) < 1e-4f) return;
  if (trail.size() >= kMaxTrailPoints)
    trail.erase(trail.begin(), trail.begin() + kMaxTrailPoints / 4);
  trail.push_back(p);
}

void record_trail(DemoState& s) {
  if (!s.trail) return;
  push_point(s.trail_stack, nose(euler_matrix(s.order, s.angles)));
  push_point(s.trail_model,
             nose(s.mode == Mode::Matrix ? s.matrix.r() : glm::mat3_cast(s.quat.q())));
}

void start_animation(DemoState& s, const Command& c) {
  Animation a;
  a.ticks = ticks_for(c.seconds);
  a.frame = s.frame;
  a.degrees = c.degrees;
  a.angles0 = s.angles;
  a.quat0 = s.quat;
  a.matrix0 = s.matrix;
  if (c.kind == CommandKind::Interpolate) {
    a.kind = Animation::Kind::Interpolate;
    a.angles1 = c.angles;
    a.quat1 = euler_quat(s.order, c.angles);
  } else if (c.inner == CommandKind::Rotate && c.repeat > 1) {
    a.kind = Animation::Kind::Count;
    a.axis = c.axis;
    a.count = c.repeat;
  } else if (c.inner == CommandKind::Turn) {
    a.gimbal = c.gimbal;
  } else if (c.inner == CommandKind::Rotate) {
    a.axis = c.axis;
  } else {  // nudge
    const NudgeTarget t = nudge_target(s, c.axis);
    a.gimbal = t.gimbal;
    if (t.stack && !t.gimbal) s.note = no_gimbal_note(s.order, c.axis);
    if (t.model) a.axis = c.axis;
  }
  s.animation = a;
}

void tick(DemoState& s) {
  Animation& a = *s.animation;
  ++a.done;
  const bool last = a.done >= a.ticks;
  const double f = last ? 1.0 : a.fraction();
  switch (a.kind) {
    case Animation::Kind::Sweep:
      if (a.gimbal) {
        const int k = static_cast<int>(*a.gimbal);
        s.angles[k] = wrap_deg(a.angles0[k] + a.degrees * f);
      }
      if (a.axis) {
        s.quat = a.quat0;
        s.matrix = a.matrix0;
        rotate_models(s, *a.axis, a.degrees * f, a.frame, 1);
      }
      break;
    case Animation::Kind::Count: {
      const auto upto = [&](int t) { return a.count * static_cast<std::uint64_t>(t) / a.ticks; };
      rotate_models(s, *a.axis, a.degrees, a.frame, upto(a.done) - upto(a.done - 1));
      break;
    }
    case Animation::Kind::Interpolate: {
      for (int k = 0; k < 3; ++k)
        s.angles[k] = wrap_deg(a.angles0[k] + (a.angles1[k] - a.angles0[k]) * f);
      const glm::quat q = last ? a.quat1 : glm::slerp(a.quat0.q(), a.quat1, static_cast<float>(f));
      s.quat = a.quat0;
      s.quat.set(q);
      s.matrix = a.matrix0;
      s.matrix.set(glm::mat3_cast(q));
      break;
    }
  }
  if (last) s.animation.reset();
}

void follow_quaternion(DemoState& s) {
  if (s.follow && s.mode == Mode::Split) s.angles = quat_to_euler(s.order, s.quat.q());
}

}  // namespace

void apply(DemoState& s, const Command& c) {
  if (const std::string p = mode_problem(c, s.mode); !p.empty()) throw std::logic_error(p);
  const bool moves = moves_orientation(c.kind);
  if (moves && s.animation) {
    while (s.animation) {
      tick(s);
      follow_quaternion(s);
      record_trail(s);
    }
  }
  if (moves && c.kind != CommandKind::Follow) s.note.clear();
  switch (c.kind) {
    case CommandKind::Mode: {
      const Mode to = mode_after(c, s.mode);
      if (to == s.mode) break;
      // Switching keeps the aircraft where it is: the new model starts from the old orientation.
      // Split holds both a stack and a quaternion, so leaving it needs no conversion.
      if (s.mode == Mode::Euler) {
        s.quat.set(euler_quat(s.order, s.angles));
        s.matrix.set(euler_matrix(s.order, s.angles));
      } else if ((to == Mode::Euler || to == Mode::Split) && s.mode != Mode::Split) {
        s.angles = s.display_angles();
      }
      s.mode = to;
      break;
    }
    case CommandKind::Order:
      // The angles stay: the same three angles in another order are another orientation.
      if (c.step != 0) {
        const auto& all = all_orders();
        const int n = static_cast<int>(all.size());
        int i = 0;
        while (i < n && all[static_cast<size_t>(i)] != s.order) ++i;
        s.order = all[static_cast<size_t>((i + c.step + n) % n)];
      } else {
        s.order = c.order;
      }
      break;
    case CommandKind::Frame:
      if (c.op == SwitchOp::Toggle)
        s.frame = s.frame == Frame::Global ? Frame::Local : Frame::Global;
      else
        s.frame = c.frame;
      break;
    case CommandKind::Euler:
      for (int k = 0; k < 3; ++k) s.angles[k] = wrap_deg(c.angles[k]);
      break;
    case CommandKind::Turn: {
      const int k = static_cast<int>(c.gimbal);
      s.angles[k] = wrap_deg(s.angles[k] + c.degrees);
      break;
    }
    case CommandKind::Rotate:
      // Both stores take every rotation so that switching between them compares like with like.
      rotate_models(s, c.axis, c.degrees, s.frame, c.repeat);
      break;
    case CommandKind::Nudge: {
      const NudgeTarget t = nudge_target(s, c.axis);
      if (t.gimbal) {
        const int k = static_cast<int>(*t.gimbal);
        s.angles[k] = wrap_deg(s.angles[k] + c.degrees);
      } else if (t.stack) {
        s.note = no_gimbal_note(s.order, c.axis);
      }
      if (t.model) rotate_models(s, c.axis, c.degrees, s.frame, 1);
      break;
    }
    case CommandKind::Renormalise:
      if (c.op == SwitchOp::Set) s.quat.set_renormalise(c.on);
      if (c.op == SwitchOp::Toggle) s.quat.set_renormalise(!s.quat.renormalise_enabled());
      // Switched on by hand (or "now"): normalise at once, so the effect shows without a turn.
      if (c.op == SwitchOp::Now || (c.op == SwitchOp::Toggle && s.quat.renormalise_enabled()))
        s.quat.set(glm::normalize(s.quat.q()));
      break;
    case CommandKind::Orthonormalise:
      if (c.op == SwitchOp::Set) s.matrix.set_orthonormalise(c.on);
      if (c.op == SwitchOp::Toggle) s.matrix.set_orthonormalise(!s.matrix.orthonormalise_enabled());
      if (c.op == SwitchOp::Now || (c.op == SwitchOp::Toggle && s.matrix.orthonormalise_enabled()))
        s.matrix.set(orthonormalise(s.matrix.r()));
      break;
    case CommandKind::Exaggerate: s.matrix.set_exaggerate_bits(c.bits); break;
    case CommandKind::Reset:
      s.angles = EulerAngles(0.0);
      s.quat.reset();
      s.matrix.reset();
      s.trail_stack.clear();
      s.trail_model.clear();
      break;
    case CommandKind::Defaults: {
      DemoState fresh;
      fresh.hud = s.hud;
      fresh.hud_scale = s.hud_scale;
      s = fresh;
      break;
    }
    case CommandKind::View: s.camera = c.camera; break;
    case CommandKind::Orbit:
      s.camera.yaw_deg = wrap_deg(s.camera.yaw_deg + c.camera.yaw_deg);
      s.camera.pitch_deg = std::clamp(s.camera.pitch_deg + c.camera.pitch_deg, -89.0, 89.0);
      break;
    case CommandKind::Zoom:
      s.camera.distance = std::clamp(s.camera.distance * c.factor,
                                     std::min(kMinViewDistance, s.camera.distance),
                                     std::max(kMaxViewDistance, s.camera.distance));
      break;
    case CommandKind::Hud: s.hud = c.on; break;
    case CommandKind::HudScale:
      s.hud_scale =
          std::clamp(c.step > 0 ? s.hud_scale * kHudScaleStep : s.hud_scale / kHudScaleStep,
                     kMinHudScale, kMaxHudScale);
      break;
    case CommandKind::Help: s.help = c.op == SwitchOp::Toggle ? !s.help : c.on; break;
    case CommandKind::Caption: s.caption = c.text; break;
    case CommandKind::Trail:
      if (c.op == SwitchOp::Now) {
        s.trail_stack.clear();
        s.trail_model.clear();
      } else {
        s.trail = c.op == SwitchOp::Toggle ? !s.trail : c.on;
        // A new trail starts where the aircraft is; switched off, the trail goes.
        if (!s.trail) {
          s.trail_stack.clear();
          s.trail_model.clear();
        }
        record_trail(s);
      }
      break;
    case CommandKind::Ghost:
      if (c.op == SwitchOp::Now) {
        s.ghosts.clear();
      } else {
        if (s.ghosts.size() >= kMaxGhosts) s.ghosts.erase(s.ghosts.begin());
        s.ghosts.push_back({s.orientation(), glm::vec3(c.angles), c.text});
      }
      break;
    case CommandKind::Follow: s.follow = c.op == SwitchOp::Toggle ? !s.follow : c.on; break;
    case CommandKind::Animate:
    case CommandKind::Interpolate: start_animation(s, c); break;
    case CommandKind::Tick:
      if (c.on) {
        while (s.animation) {
          tick(s);
          follow_quaternion(s);
          record_trail(s);
        }
      } else if (s.animation) {
        tick(s);
      }
      break;
    case CommandKind::Screenshot:
    case CommandKind::Wait:
    case CommandKind::Step:
    case CommandKind::Scene:
    case CommandKind::Quit: break;
  }
  if (moves || c.kind == CommandKind::Tick) {
    follow_quaternion(s);
    record_trail(s);
  }
}

}  // namespace gd
