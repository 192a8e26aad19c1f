// Verbs about time and the course of a scene: timed commands, starting over, and the driver
// verbs (wait, step, screenshot) that the player or the viewer act on.
#include "app/scenes/animation.h"
#include "app/verbs/verb_args.h"
#include "app/verbs/verbs.h"

namespace gd::verbs {

namespace {

std::string parse_defaults(const Verb::Words& a, std::string_view, Command&) {
  return expect_args("defaults", 0, a, "defaults");
}

void apply_defaults(DemoState& s, const Command&) { start_over(s); }

Mode euler_mode(const Command&, Mode) { return Mode::Euler; }

std::string parse_animate(const Verb::Words& a, std::string_view line, Command& c) {
  if (a.size() < 2)
    return "'animate' needs a duration and a command: animate SECONDS turn|nudge|rotate ... or "
           "animate SECONDS repeat N rotate ...";
  const std::string_view inner = a[1];
  if (inner != "turn" && inner != "nudge" && inner != "rotate" && inner != "repeat" &&
      inner != "cturn")
    return "'animate' spreads only turn, nudge, rotate, repeat and cturn over time, not " +
           quoted(inner);
  // The rest is a command of its own: the same checks and messages.
  ParsedLine rest = parse_line(line.substr(static_cast<size_t>(inner.data() - line.data())));
  if (!rest.error.empty()) return rest.error;
  c.inner = std::make_shared<const Command>(*rest.command());
  return parse_seconds(a[0], "animate", c.seconds);
}

void apply_animate(DemoState& s, const Command& c) { start_sweep(s, *c.inner, c.seconds); }

constexpr const char* kInterpolateUsage =
    "interpolate SECONDS OUTER MIDDLE INNER [slerp|nlerp|euler] [short|long]";

std::optional<InterpMethod> method_named(std::string_view w) {
  for (InterpMethod m : {InterpMethod::Slerp, InterpMethod::Nlerp, InterpMethod::Euler})
    if (w == method_name(m)) return m;
  return std::nullopt;
}

// The words after the angles: a method and a way, each at most once, in either order. c.text
// keeps the method's name ("" when none is given), c.step the way (0 short, 1 long).
std::string parse_method_and_way(const Verb::Words& words, Command& c) {
  std::optional<Way> way;
  for (const std::string_view w : words) {
    if (method_named(w) && c.text.empty()) c.text = std::string(w);
    else if (parse_way(w) && !way) way = parse_way(w);
    else
      return "bad interpolation method " + quoted(w) +
             ": expected slerp, nlerp or euler, and short or long, each at most once";
  }
  if (c.text == "euler" && way)
    return "'interpolate ... euler' lerps the angles: it has no short or long way (slerp and "
           "nlerp have)";
  c.step = way == Way::Long ? 1 : 0;
  return {};
}

std::string parse_interpolate(const Verb::Words& a, std::string_view, Command& c) {
  if (a.size() < 4 || a.size() > 6)
    return "'interpolate' takes 4 arguments and at most a method and a way (" +
           std::string(kInterpolateUsage) + "), got " + std::to_string(a.size());
  if (auto e = parse_angles(a, 1, c.vec); !e.empty()) return e;
  if (auto e = parse_seconds(a[0], "interpolate", c.seconds); !e.empty()) return e;
  return parse_method_and_way(Verb::Words(a.begin() + 4, a.end()), c);
}

Way way_of(const Command& c) { return c.step == 1 ? Way::Long : Way::Short; }

std::string check_interpolate(const DemoState& s, const Command& c) {
  return interpolation_problem(s, c.vec, way_of(c));
}

void apply_interpolate(DemoState& s, const Command& c) {
  start_interpolation(s, c.vec, c.seconds, method_named(c.text), way_of(c));
}

std::string parse_wait(const Verb::Words& a, std::string_view, DriverAction& d) {
  if (auto e = expect_args("wait", 1, a, "wait SECONDS"); !e.empty()) return e;
  d.kind = DriverAction::Kind::Wait;
  return parse_seconds(a[0], "wait", d.seconds);
}

std::string parse_step(const Verb::Words& a, std::string_view, DriverAction& d) {
  d.kind = DriverAction::Kind::Step;
  return expect_args("step", 0, a, "step");
}

std::string parse_screenshot(const Verb::Words& a, std::string_view, DriverAction& d) {
  if (auto e = expect_args("screenshot", 1, a, "screenshot NAME.png"); !e.empty()) return e;
  const std::string_view p = a[0];
  if (p.size() < 5 || p.substr(p.size() - 4) != ".png")
    return "bad screenshot name " + quoted(p) + ": must end in .png";
  d.kind = DriverAction::Kind::Screenshot;
  d.path = std::string(p);
  return {};
}

// record start FILE | record stop: the file's ending picks the format, as --record's does.
std::string parse_record(const Verb::Words& a, std::string_view, DriverAction& d) {
  d.kind = DriverAction::Kind::Record;
  if (a.size() == 1 && a[0] == "stop") {
    d.stop = true;
    return {};
  }
  if (a.size() == 2 && a[0] == "start") {
    d.path = std::string(a[1]);
    return {};
  }
  return "'record' takes start FILE or stop (record start lecture.mp4)";
}

}  // namespace

const std::vector<Verb>& timeline() {
  static const std::vector<Verb> rows = {
      state_verb("defaults", "",
                 "everything back to the start state except HUD size and "
                 "visibility",
                 parse_defaults, apply_defaults)
          .moving()
          .changes_mode(euler_mode),
      state_verb("animate", "SECONDS turn|nudge|rotate|repeat|cturn ...",
                 "spread a turn, nudge, cturn or [repeat N] rotate over time", parse_animate,
                 apply_animate)
          .moving(),
      state_verb("interpolate", "SECONDS OUTER MIDDLE INNER [slerp|nlerp|euler] [short|long]",
                 "to those angles over time: the stack lerps its angles, the quaternion slerps "
                 "(or nlerps, or follows the lerp) the short or the long way; in euler mode a "
                 "slerp or nlerp re-solves the stack",
                 parse_interpolate, apply_interpolate)
          .moving()
          .checked(check_interpolate),
      driver_verb("wait", "SECONDS", "viewer: pause for a time; headless: no pause", parse_wait),
      driver_verb("step", "", "viewer: wait for Space; headless: no pause", parse_step),
      driver_verb("screenshot", "NAME.png",
                  "write the current frame (relative to the current folder)", parse_screenshot),
      driver_verb("record", "start FILE|stop",
                  "viewer: record the window to FILE (.mp4, .webm, .gif or DIR/) until "
                  "`record stop`; headless: use --record",
                  parse_record),
  };
  return rows;
}

}  // namespace gd::verbs
