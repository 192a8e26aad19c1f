#include "app/commands.h"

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

std::string quoted(std::string_view w) { return "'" + std::string(w) + "'"; }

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
    else return fail("bad mode " + quoted(w[1]) + ": expected euler, quaternion or matrix");
    return ok(c);
  }
  if (name == "order") {
    if (auto e = expect_args(name, 1, nargs, "order XYZ|XZY|...|ZYZ"); !e.empty()) return fail(e);
    const auto o = parse_order(w[1]);
    if (!o)
      return fail("bad order " + quoted(w[1]) +
                  ": expected one of XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ");
    c.kind = CommandKind::Order;
    c.order = *o;
    return ok(c);
  }
  if (name == "frame") {
    if (auto e = expect_args(name, 1, nargs, "frame global|local"); !e.empty()) return fail(e);
    const auto f = parse_frame(w[1]);
    if (!f) return fail("bad frame " + quoted(w[1]) + ": expected global or local");
    c.kind = CommandKind::Frame;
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
    const auto b = parse_on_off(w[1]);
    if (!b) return fail("bad switch " + quoted(w[1]) + ": expected on or off");
    c.kind = name == "hud"           ? CommandKind::Hud
             : name == "renormalise" ? CommandKind::Renormalise
                                     : CommandKind::Orthonormalise;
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
    const size_t start = line.find("caption") + 7;
    std::string_view rest = line.substr(start);
    while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.remove_prefix(1);
    while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\t' || rest.back() == '\r'))
      rest.remove_suffix(1);
    c.text = std::string(rest);
    return ok(c);
  }
  return fail("unknown command " + quoted(name) +
              " (known: mode order frame euler turn rotate repeat renormalise orthonormalise "
              "exaggerate reset view screenshot hud caption)");
}

std::string mode_problem(const Command& c, Mode mode) {
  if (c.kind == CommandKind::Rotate && mode == Mode::Euler)
    return "'rotate' accumulates in quaternion and matrix modes; the mode here is euler "
           "(use 'turn' or 'euler', or 'mode quaternion' first)";
  if ((c.kind == CommandKind::Turn || c.kind == CommandKind::Euler) && mode != Mode::Euler)
    return "'" + std::string(c.kind == CommandKind::Turn ? "turn" : "euler") +
           "' sets the gimbal stack, which exists in euler mode; the mode here is " +
           mode_name(mode) + " (use 'mode euler' first)";
  return {};
}

std::optional<Camera> named_view(std::string_view name) {
  if (name == "front") return Camera{0.0, 0.0, 4.2};
  if (name == "side") return Camera{90.0, 0.0, 4.2};
  if (name == "top") return Camera{0.0, 89.0, 4.2};
  if (name == "three-quarter") return Camera{};
  return std::nullopt;
}

void apply(DemoState& s, const Command& c) {
  if (const std::string p = mode_problem(c, s.mode); !p.empty()) throw std::logic_error(p);
  switch (c.kind) {
    case CommandKind::Mode:
      if (c.mode == s.mode) break;
      // Switching keeps the aircraft where it is: the new model starts from the old orientation.
      if (s.mode == Mode::Euler) {
        s.quat.set(euler_quat(s.order, s.angles));
        s.matrix.set(euler_matrix(s.order, s.angles));
      } else if (c.mode == Mode::Euler) {
        s.angles = s.display_angles();
      }
      s.mode = c.mode;
      break;
    case CommandKind::Order:
      // The angles stay: the same three angles in another order are another orientation.
      s.order = c.order;
      break;
    case CommandKind::Frame: s.frame = c.frame; break;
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
    {
      const glm::quat dq = axis_quat(c.axis, c.degrees);
      const glm::mat3 dr = axis_rotation(c.axis, c.degrees);
      for (std::uint64_t n = 0; n < c.repeat; ++n) {
        s.quat.rotate(dq, s.frame);
        s.matrix.rotate(dr, s.frame);
      }
      break;
    }
    case CommandKind::Renormalise: s.quat.set_renormalise(c.on); break;
    case CommandKind::Orthonormalise: s.matrix.set_orthonormalise(c.on); break;
    case CommandKind::Exaggerate: s.matrix.set_exaggerate_bits(c.bits); break;
    case CommandKind::Reset:
      s.angles = EulerAngles(0.0);
      s.quat.reset();
      s.matrix.reset();
      break;
    case CommandKind::View: s.camera = c.camera; break;
    case CommandKind::Screenshot: break;
    case CommandKind::Hud: s.hud = c.on; break;
    case CommandKind::Caption: s.caption = c.text; break;
  }
}

}  // namespace gd
