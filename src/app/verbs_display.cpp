// Verbs that change what is shown besides the orientation: the HUD, captions, the key overlay,
// nose trails and ghosts.
#include <algorithm>

#include "app/motion.h"
#include "app/verb_args.h"
#include "app/verbs.h"

namespace gd::verbs {

namespace {

std::string parse_hud(const Verb::Words& a, std::string_view, Command& c) {
  if (auto e = expect_args("hud", 1, a, "on|off"); !e.empty()) return e;
  if (a[0] == "bigger" || a[0] == "smaller") {
    c.step = a[0] == "bigger" ? 1 : -1;
    return {};
  }
  if (a[0] == "on" || a[0] == "off") {
    c.sw = a[0] == "on" ? Switch::On : Switch::Off;
    return {};
  }
  return "bad switch " + quoted(a[0]) + ": expected on or off (or bigger, smaller)";
}

void apply_hud(DemoState& s, const Command& c) {
  if (c.step == 0) {
    s.hud = c.sw == Switch::On;
    return;
  }
  s.hud_scale = std::clamp(c.step > 0 ? s.hud_scale * kHudScaleStep : s.hud_scale / kHudScaleStep,
                           kMinHudScale, kMaxHudScale);
}

std::string parse_caption(const Verb::Words& a, std::string_view line, Command& c) {
  c.text = a.empty() ? std::string() : text_from(line, a[0]);
  return {};
}

void apply_caption(DemoState& s, const Command& c) { s.caption = c.text; }

std::string parse_help(const Verb::Words& a, std::string_view, Command& c) {
  if (auto e = expect_args("help", 1, a, "help on|off|toggle"); !e.empty()) return e;
  return parse_switch(a[0], nullptr, "on|off|toggle", c.sw);
}

void apply_help(DemoState& s, const Command& c) {
  s.help = c.sw == Switch::Toggle ? !s.help : c.sw == Switch::On;
}

std::string parse_trail(const Verb::Words& a, std::string_view, Command& c) {
  if (auto e = expect_args("trail", 1, a, "trail on|off|toggle|clear"); !e.empty()) return e;
  return parse_switch(a[0], "clear", "on|off|toggle|clear", c.sw);
}

void apply_trail(DemoState& s, const Command& c) {
  if (c.sw == Switch::Now) {
    clear_trails(s);
    return;
  }
  s.trail = c.sw == Switch::Toggle ? !s.trail : c.sw == Switch::On;
  // A new trail starts where the aircraft is; switched off, the trail goes.
  if (!s.trail) clear_trails(s);
  record_trail(s);
}

std::string parse_ghost(const Verb::Words& a, std::string_view line, Command& c) {
  if (a.size() == 1 && a[0] == "clear") {
    c.sw = Switch::Now;
    return {};
  }
  if (a.empty() || a[0] != "at") {
    c.text = a.empty() ? std::string() : text_from(line, a[0]);
    return {};
  }
  if (a.size() < 4) return "'ghost at' needs a place: ghost at X Y Z [LABEL]";
  if (auto e = parse_vec3(a, 1, 10.0, "bad ghost place ", "a number from -10 to 10", c.vec);
      !e.empty())
    return e;
  c.text = a.size() > 4 ? text_from(line, a[4]) : std::string();
  return {};
}

void apply_ghost(DemoState& s, const Command& c) {
  if (c.sw == Switch::Now) {
    s.ghosts.clear();
    return;
  }
  if (s.ghosts.size() >= kMaxGhosts) s.ghosts.erase(s.ghosts.begin());
  s.ghosts.push_back({s.orientation(), glm::vec3(c.vec), c.text});
}

}  // namespace

const std::vector<Verb>& display() {
  static const std::vector<Verb> rows = {
      state_verb("hud", "on|off|bigger|smaller", "HUD shown or hidden; size times or over 1.15 (0.5 to 2.5)",
                 parse_hud, apply_hud),
      state_verb("caption", "TEXT", "one caption line at the bottom (none: remove it)",
                 parse_caption, apply_caption),
      state_verb("help", "on|off|toggle", "the key overlay", parse_help, apply_help),
      state_verb("trail", "on|off|toggle|clear",
                 "nose-tip path of the stack and of the quaternion or matrix", parse_trail,
                 apply_trail),
      state_verb("ghost", "[LABEL] or at X Y Z [LABEL] or clear",
                 "a translucent copy of the current orientation (up to 8)", parse_ghost,
                 apply_ghost),
  };
  return rows;
}

}  // namespace gd::verbs
