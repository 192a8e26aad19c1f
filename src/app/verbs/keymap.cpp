#include "app/verbs/keymap.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "app/verbs/verb_args.h"

namespace gd {

std::string key_name(Key k) {
  if (k >= Key::A && k <= Key::Z)
    return std::string(1,
                       static_cast<char>('A' + (static_cast<int>(k) - static_cast<int>(Key::A))));
  if (k >= Key::Num0 && k <= Key::Num9)
    return std::to_string(static_cast<int>(k) - static_cast<int>(Key::Num0));
  switch (k) {
    case Key::Space: return "Space";
    case Key::Enter: return "Enter";
    case Key::Escape: return "Esc";
    case Key::Tab: return "Tab";
    case Key::Minus: return "-";
    case Key::Plus: return "+";
    case Key::F1: return "F1";
    case Key::Home: return "Home";
    case Key::PageUp: return "PgUp";
    case Key::PageDown: return "PgDn";
    case Key::Period: return ".";
    default: return "?";
  }
}

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// One row of the table. (Not named bind: with libc++, the std::string argument brings std::bind
// in by argument-dependent lookup, and it wins.)
KeyBinding key_row(Key key, bool shift, bool repeats, const std::string& line, const char* group) {
  const ParsedLine p = parse_line(line);
  if (!p.command()) throw std::logic_error("key table: '" + line + "': " + p.error);
  return {key, shift, repeats, false, false, line, *p.command(), group};
}

KeyBinding act(Key key, bool shift, const DriverAction& a, const char* group) {
  return {key, shift, false, false, false, describe(a), a, group};
}

DriverAction action(DriverAction::Kind kind, int scene = 0, int step = 0) {
  DriverAction a;
  a.kind = kind;
  a.scene = scene;
  a.step = step;
  return a;
}

// Pitch about X, yaw about Y, roll about Z (DESIGN.md body axes). +X turns the nose (+Z) down,
// +Y turns it to the left wing (+X), +Z lowers the right wing (-X): W nose down, A yaw left, E
// roll right, as in a flight simulator.
void add_turning_keys(std::vector<KeyBinding>& t) {
  const struct {
    Key key;
    char axis;
    double sign;
    const char* group;
  } turns[] = {
      {Key::W, 'x', +1, "pitch: nose down / up"},  {Key::S, 'x', -1, "pitch: nose down / up"},
      {Key::A, 'y', +1, "yaw: nose left / right"}, {Key::D, 'y', -1, "yaw: nose left / right"},
      {Key::Q, 'z', -1, "roll: L / R wing down"},  {Key::E, 'z', +1, "roll: L / R wing down"}};
  // Each pair, then its Shift steps: key_help() folds those into the pair's row.
  for (size_t pair = 0; pair < 6; pair += 2) {
    for (double step : {kStepDegrees, kFineStepDegrees}) {
      for (size_t k = pair; k < pair + 2; ++k) {
        const auto& turn = turns[k];
        KeyBinding b =
            key_row(turn.key, step == kFineStepDegrees, true,
                    std::string("nudge ") + turn.axis + " " + number(turn.sign * step), turn.group);
        b.fine = b.shift;
        t.push_back(b);
      }
    }
  }
}

std::vector<KeyBinding> make_table() {
  using Kind = DriverAction::Kind;
  std::vector<KeyBinding> t;
  add_turning_keys(t);
  t.push_back(
      key_row(Key::M, false, false, "mode next", "euler, quaternion, matrix, split, complex"));
  t.push_back(
      key_row(Key::M, true, false, "mode previous", "euler, quaternion, matrix, split, complex"));
  t.push_back(key_row(Key::G, false, false, "frame toggle", "global / local frame"));
  t.push_back(key_row(Key::O, false, false, "order next", "all 12 rotation orders"));
  t.push_back(key_row(Key::O, true, false, "order previous", "all 12 rotation orders"));
  t.push_back(key_row(Key::R, false, false, "reset", "the orientation"));
  t.push_back(key_row(Key::N, false, false, "renormalise toggle", "the quaternion's length"));
  t.push_back(key_row(Key::U, false, false, "orthonormalise toggle", "the matrix"));
  t.push_back(key_row(Key::F, false, false, "follow toggle", "split: stack follows q"));
  t.push_back(key_row(Key::T, false, false, "trail toggle", "nose trail"));
  t.push_back(key_row(Key::K, false, false, "plot next", "plot: angles, rates, speed, off"));
  t.push_back(key_row(Key::I, false, false, "forms toggle", "panel: the four forms"));
  t.push_back(key_row(Key::X, false, false, "vector toggle", "v = (1, 1, 1) and q v q^-1"));
  t.push_back(key_row(Key::Plus, false, true, "hud bigger", "HUD size"));
  t.push_back(key_row(Key::Minus, false, true, "hud smaller", "HUD size"));
  t.push_back(key_row(Key::V, false, false, "hud detail", "HUD: compact / full"));
  t.push_back(act(Key::P, false, action(Kind::Screenshot), "gimbal-demo-NNNN.png here"));
  t.push_back(act(Key::P, true, action(Kind::Record), "gimbal-demo-NNNN.mp4 here"));
  t.push_back(key_row(Key::C, false, false, "view three-quarter", "the default view"));
  t.push_back(key_row(Key::Home, false, false, "view three-quarter", "the default view"));
  for (int n = 1; n <= 9; ++n)
    t.push_back(act(static_cast<Key>(static_cast<int>(Key::Num0) + n), false,
                    action(Kind::Scene, n), "lecture scene"));
  t.push_back(act(Key::Num0, false, action(Kind::Scene, 0), "back to free play"));
  t.push_back(act(Key::L, false, action(Kind::Scene, 0, +1), "lecture scenes in turn"));
  t.push_back(act(Key::L, true, action(Kind::Scene, 0, -1), "lecture scenes in turn"));
  t.push_back(act(Key::Space, false, action(Kind::Step), "next step, or skip ahead"));
  t.push_back(act(Key::Enter, false, action(Kind::Step), "next step, or skip ahead"));
  // What a presenter remote sends: PgDn / PgUp, and B or '.' to blank the screen.
  t.push_back(act(Key::PageDown, false, action(Kind::Step), "remote: next / previous step"));
  t.push_back(act(Key::PageUp, false, action(Kind::Step, 0, -1), "remote: next / previous step"));
  t.push_back(key_row(Key::B, false, false, "blank toggle", "black screen (remote)"));
  t.push_back(key_row(Key::Period, false, false, "blank toggle", "black screen (remote)"));
  t.push_back(key_row(Key::H, false, false, "help toggle", "this help"));
  t.push_back(key_row(Key::F1, false, false, "help toggle", "this help"));
  KeyBinding quit = act(Key::Escape, false, action(Kind::Quit), "close the window");
  quit.on_release = true;
  t.push_back(quit);
  return t;
}

// "a b c", "a b d" -> "a b c / d": the words all texts share, then what differs; more than four
// alternatives are shown as a range, "first .. last".
std::string alternatives(const std::vector<std::string>& texts) {
  std::vector<std::vector<std::string_view>> words;
  for (const std::string& t : texts) words.push_back(split_words(t));
  size_t common = 0;
  const auto shared = [&](size_t i) {
    for (const auto& w : words)
      if (w.size() <= i + 1 || w[i] != words[0][i]) return false;
    return true;
  };
  while (shared(common)) ++common;
  std::vector<std::string> tails;
  for (const auto& w : words) {
    std::string tail;
    for (size_t i = common; i < w.size(); ++i)
      tail += std::string(tail.empty() ? "" : " ") + std::string(w[i]);
    if (tails.empty() || tails.back() != tail) tails.push_back(tail);
  }
  std::string head;
  for (size_t i = 0; i < common; ++i) head += std::string(words[0][i]) + " ";
  if (tails.size() > 4) return head + tails.front() + " .. " + tails.back();
  std::string out = head;
  for (size_t i = 0; i < tails.size(); ++i) out += (i ? " / " : "") + tails[i];
  return out;
}

}  // namespace

const std::vector<KeyBinding>& key_bindings() {
  static const std::vector<KeyBinding> table = make_table();
  return table;
}

std::optional<Input> map_key(Key key, Mods mods, KeyEvent event) {
  const KeyBinding* found = nullptr;
  for (const KeyBinding& b : key_bindings()) {
    if (b.key != key) continue;
    if (b.shift == mods.shift) {
      found = &b;
      break;
    }
    if (!b.shift && !found) found = &b;
  }
  if (!found) return std::nullopt;
  if (found->on_release != (event == KeyEvent::Release)) return std::nullopt;
  // Only turning keys and HUD size repeat: a held toggle would flicker.
  if (event == KeyEvent::Repeat && !found->repeats) return std::nullopt;
  return found->input;
}

Command drag_command(double dx, double dy) {
  // Dragging right turns the scene right (the camera left); dragging down tilts it towards the
  // viewer (the camera up).
  Command c;
  c.verb = find_verb("orbit");
  c.vec = {-dx * kOrbitDegreesPerPixel, dy * kOrbitDegreesPerPixel, 0.0};
  return c;
}

Command grab_command(GrabStep step, const glm::dvec2& at) {
  Command c;
  c.verb = find_verb("drag");
  c.step = static_cast<int>(step);
  c.values = {at.x, at.y};
  return c;
}

Command hover_command(const std::optional<glm::dvec2>& at) {
  Command c;
  c.verb = find_verb("hover");
  if (at) c.values = {at->x, at->y};  // none: `hover off`
  return c;
}

Command scroll_command(double notches) {
  Command c;
  c.verb = find_verb("zoom");
  c.factor = std::pow(kZoomPerNotch, notches);
  return c;
}

std::vector<KeyHelp> key_help() {
  std::vector<KeyHelp> rows;
  const std::vector<KeyBinding>& t = key_bindings();
  for (size_t i = 0; i < t.size();) {
    size_t j = i;
    bool all_shifted = true;
    for (; j < t.size() && std::string_view(t[j].group) == t[i].group; ++j)
      all_shifted &= t[j].shift;
    std::vector<std::string> keys, texts, fine;
    for (size_t k = i; k < j; ++k) {
      if (t[k].fine) {
        fine.push_back(std::string(split_words(t[k].text).back()));
        continue;
      }
      keys.push_back((t[k].shift && !all_shifted ? "Shift+" : "") + key_name(t[k].key));
      texts.push_back(t[k].text);
    }
    std::string does = alternatives(texts);
    if (!fine.empty()) does += ", Shift " + alternatives(fine);
    rows.push_back({(all_shifted ? "Shift+" : "") + alternatives(keys), does, t[i].group});
    i = j;
  }
  rows.push_back({"left drag", find_verb("drag")->name, "a ring, else the arcball"});
  rows.push_back({"right drag",
                  std::string(find_verb("orbit")->name) + "; wheel: " + find_verb("zoom")->name,
                  "the camera (Shift+drag too)"});
  return rows;
}

std::string repeating_keys() {
  std::string keys;
  for (const KeyBinding& b : key_bindings())
    if (b.repeats && !b.shift) keys += (keys.empty() ? "" : " ") + key_name(b.key);
  return keys;
}

std::string key_table_listing() {
  std::string out;
  for (const KeyBinding& b : key_bindings())
    out += key_name(b.key) + "\t" + (b.shift ? "shift" : "-") + "\t" + b.text + "\n";
  return out;
}

}  // namespace gd
