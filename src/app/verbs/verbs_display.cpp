// Verbs that change what is shown besides the orientation: the HUD, captions, the key overlay,
// nose trails and ghosts.
#include <algorithm>

#include "app/state/motion.h"
#include "app/verbs/verb_args.h"
#include "app/verbs/verbs.h"

namespace gd::verbs {

namespace {

// hud on|off (shown), bigger|smaller (size), compact|full|detail (the main panel's lines; detail
// switches between the two).
enum HudChange { kShow, kSize, kDetail };

std::string parse_hud(const Verb::Words& a, std::string_view, Command& c) {
  if (auto e = expect_args("hud", 1, a, "on|off"); !e.empty()) return e;
  if (a[0] == "bigger" || a[0] == "smaller") {
    c.count = kSize;
    c.step = a[0] == "bigger" ? 1 : -1;
  } else if (a[0] == "compact" || a[0] == "full" || a[0] == "detail") {
    c.count = kDetail;
    c.sw = a[0] == "compact" ? Switch::On : a[0] == "full" ? Switch::Off : Switch::Toggle;
  } else if (a[0] == "on" || a[0] == "off") {
    c.count = kShow;
    c.sw = a[0] == "on" ? Switch::On : Switch::Off;
  } else {
    return "bad switch " + quoted(a[0]) +
           ": expected on or off (or bigger, smaller, compact, full, detail)";
  }
  return {};
}

void apply_hud(DemoState& s, const Command& c) {
  switch (c.count) {
    case kShow: s.hud = c.sw == Switch::On; break;
    case kSize:
      s.hud_scale =
          std::clamp(c.step > 0 ? s.hud_scale * kHudScaleStep : s.hud_scale / kHudScaleStep,
                     kMinHudScale, kMaxHudScale);
      break;
    default: s.hud_compact = c.sw == Switch::Toggle ? !s.hud_compact : c.sw == Switch::On; break;
  }
}

std::string says_hud(const DemoState& s) {
  return std::string("HUD: ") + (s.hud ? s.hud_compact ? "compact" : "full" : "off");
}

std::string parse_blank(const Verb::Words& a, std::string_view, Command& c) {
  if (auto e = expect_args("blank", 1, a, "blank on|off|toggle"); !e.empty()) return e;
  return parse_switch(a[0], nullptr, "on|off|toggle", c.sw);
}

void apply_blank(DemoState& s, const Command& c) {
  s.blank = c.sw == Switch::Toggle ? !s.blank : c.sw == Switch::On;
}

// The caption is the rest of the line as written, '#' and all.
std::string parse_caption(const Verb::Words&, std::string_view rest, Command& c) {
  c.text = trimmed(rest);
  return drawable_text(c.text, "caption");
}

void apply_caption(DemoState& s, const Command& c) {
  s.caption = c.text;
  s.caption_earlier = false;
}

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

std::string says_trail(const DemoState& s) {
  return std::string("trail: ") + (s.trail ? "on" : "off");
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
    c.text = a.empty() ? std::string() : trimmed(rest_from(line, a[0]));
    return drawable_text(c.text, "ghost label");
  }
  if (a.size() < 4) return "'ghost at' needs a place: ghost at X Y Z [LABEL]";
  // Farther out, a ghost would leave the stage too little of the view.
  if (auto e = parse_vec3(a, 1, kMaxGhostPlace, "bad ghost place ",
                          "a number from -2.5 to 2.5 (farther out is outside the view)", c.vec);
      !e.empty())
    return e;
  c.text = a.size() > 4 ? trimmed(rest_from(line, a[4])) : std::string();
  return drawable_text(c.text, "ghost label");
}

std::string room_for_a_ghost(const DemoState& s, const Command& c) {
  if (c.sw == Switch::Now || s.ghosts.size() < kMaxGhosts) return {};
  return "'ghost': " + std::to_string(kMaxGhosts) +
         " ghosts are shown already, the most there is room for ('ghost clear' removes them)";
}

void apply_ghost(DemoState& s, const Command& c) {
  if (c.sw == Switch::Now) s.ghosts.clear();
  else s.ghosts.push_back({s.orientation(), glm::vec3(c.vec), c.text});
}

}  // namespace

const std::vector<Verb>& display() {
  static const std::vector<Verb> rows = {
      state_verb("hud", "on|off|bigger|smaller|compact|full|detail",
                 "HUD shown or hidden; size times or over 1.15 (0.5 to 2.5); compact: the "
                 "essentials only, full: every number, detail: the other of the two",
                 parse_hud, apply_hud)
          .saying(says_hud),
      state_verb("blank", "on|off|toggle", "a black screen (a presenter remote's blank key)",
                 parse_blank, apply_blank),
      state_verb("caption", "TEXT", "one caption line at the bottom (none: remove it)",
                 parse_caption, apply_caption),
      state_verb("help", "on|off|toggle", "the key overlay", parse_help, apply_help),
      state_verb("trail", "on|off|toggle|clear",
                 "nose-tip path of the stack and of the quaternion or matrix", parse_trail,
                 apply_trail)
          .saying(says_trail),
      state_verb("ghost", "[LABEL] or at X Y Z [LABEL] or clear",
                 "a translucent copy of the current orientation (up to 8)", parse_ghost,
                 apply_ghost)
          .checked(room_for_a_ghost),
  };
  return rows;
}

}  // namespace gd::verbs
