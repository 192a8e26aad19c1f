// The key table: what each key does, repeat and fine steps, and that the help overlay's key rows
// come from the bindings themselves.
#include <gtest/gtest.h>

#include <set>

#include "app/screen/hud.h"
#include "app/verbs/keymap.h"
#include "app/verbs/pointer_map.h"
#include "app/verbs/verb_args.h"

namespace gd {
namespace {

Input press(Key k, bool shift = false, KeyEvent event = KeyEvent::Press) {
  Mods m;
  m.shift = shift;
  // Esc acts on release; every other key when it goes down.
  if (k == Key::Escape && event == KeyEvent::Press) event = KeyEvent::Release;
  const auto in = map_key(k, m, event);
  EXPECT_TRUE(in) << key_name(k);
  return in ? *in : Input{};
}

Command command(Key k, bool shift = false) {
  const Input in = press(k, shift);
  EXPECT_TRUE(std::holds_alternative<Command>(in)) << key_name(k);
  return std::holds_alternative<Command>(in) ? std::get<Command>(in) : Command{};
}

DriverAction action(Key k, bool shift = false) {
  const Input in = press(k, shift);
  EXPECT_TRUE(std::holds_alternative<DriverAction>(in)) << key_name(k);
  return std::holds_alternative<DriverAction>(in) ? std::get<DriverAction>(in) : DriverAction{};
}

TEST(Keymap, TurningKeysNudgeInFixedAndFineSteps) {
  const struct {
    Key k;
    Axis axis;
    double sign;
  } turns[] = {{Key::W, Axis::X, 1},  {Key::S, Axis::X, -1}, {Key::A, Axis::Y, 1},
               {Key::D, Axis::Y, -1}, {Key::Q, Axis::Z, -1}, {Key::E, Axis::Z, 1}};
  for (const auto& t : turns) {
    const Command c = command(t.k);
    EXPECT_STREQ(c.name(), "nudge");
    EXPECT_EQ(c.axis, t.axis);
    EXPECT_DOUBLE_EQ(c.degrees, t.sign * kStepDegrees);
    EXPECT_DOUBLE_EQ(command(t.k, true).degrees, t.sign * kFineStepDegrees);
    // Held down, a turning key repeats.
    EXPECT_STREQ(std::get<Command>(press(t.k, false, KeyEvent::Repeat)).name(), "nudge");
  }
}

TEST(Keymap, TogglesDoNotRepeat) {
  for (Key k : {Key::M, Key::G, Key::O, Key::R, Key::N, Key::B, Key::F, Key::T, Key::C, Key::P,
                Key::H, Key::F1, Key::Space, Key::L, Key::Num1}) {
    EXPECT_TRUE(map_key(k, {}, KeyEvent::Press)) << key_name(k);
    EXPECT_FALSE(map_key(k, {}, KeyEvent::Repeat)) << key_name(k);
    EXPECT_FALSE(map_key(k, {}, KeyEvent::Release)) << key_name(k);
  }
  EXPECT_TRUE(map_key(Key::Plus, {}, KeyEvent::Repeat));  // HUD size repeats
  EXPECT_FALSE(map_key(Key::Unknown, {}, KeyEvent::Press));
  EXPECT_FALSE(map_key(Key::Tab, {}, KeyEvent::Press));
}

// Esc closes the window when let go: its press, or a repeat of a key held since before the
// window opened, does nothing.
TEST(Keymap, EscActsOnRelease) {
  EXPECT_FALSE(map_key(Key::Escape, {}, KeyEvent::Press));
  EXPECT_FALSE(map_key(Key::Escape, {}, KeyEvent::Repeat));
  const auto quit = map_key(Key::Escape, {}, KeyEvent::Release);
  ASSERT_TRUE(quit);
  EXPECT_EQ(std::get<DriverAction>(*quit).kind, DriverAction::Kind::Quit);
}

TEST(Keymap, EachKeyMakesItsCommand) {
  EXPECT_STREQ(command(Key::M).name(), "mode");
  EXPECT_EQ(command(Key::M).step, 1);
  EXPECT_EQ(command(Key::M, true).step, -1);
  EXPECT_STREQ(command(Key::G).name(), "frame");
  EXPECT_EQ(command(Key::G).sw, Switch::Toggle);
  EXPECT_STREQ(command(Key::O).name(), "order");
  EXPECT_EQ(command(Key::O, true).step, -1);
  EXPECT_STREQ(command(Key::R).name(), "reset");
  EXPECT_STREQ(command(Key::R, true).name(), "reset");  // no Shift+R of its own
  EXPECT_STREQ(command(Key::N).name(), "renormalise");
  EXPECT_STREQ(command(Key::U).name(), "orthonormalise");
  EXPECT_STREQ(command(Key::B).name(), "blank");  // a presenter remote's blank key
  EXPECT_STREQ(command(Key::Period).name(), "blank");
  EXPECT_EQ(action(Key::PageDown).kind, DriverAction::Kind::Step);
  EXPECT_EQ(action(Key::PageUp).step, -1);
  EXPECT_STREQ(command(Key::V).name(), "hud");
  EXPECT_STREQ(command(Key::F).name(), "follow");
  EXPECT_STREQ(command(Key::T).name(), "trail");
  EXPECT_STREQ(command(Key::Plus).name(), "hud");
  EXPECT_EQ(command(Key::Plus).step, 1);
  EXPECT_EQ(command(Key::Minus).step, -1);
  EXPECT_EQ(action(Key::P).kind, DriverAction::Kind::Screenshot);
  EXPECT_TRUE(action(Key::P).path.empty());  // the viewer numbers it
  EXPECT_STREQ(command(Key::C).name(), "view");
  EXPECT_DOUBLE_EQ(command(Key::Home).vec.z, Camera{}.distance);
  EXPECT_STREQ(command(Key::H).name(), "help");
  EXPECT_STREQ(command(Key::F1).name(), "help");
  EXPECT_EQ(action(Key::Space).kind, DriverAction::Kind::Step);
  EXPECT_EQ(action(Key::Enter).kind, DriverAction::Kind::Step);
  EXPECT_EQ(action(Key::L).step, 1);
  EXPECT_EQ(action(Key::L, true).step, -1);
  EXPECT_EQ(action(Key::Num0).scene, 0);
  EXPECT_EQ(action(Key::Num9).scene, 9);
  EXPECT_EQ(action(Key::Escape).kind, DriverAction::Kind::Quit);
}

TEST(Keymap, EveryBindingIsItsScriptLine) {
  // A binding's text is the script line it runs (or its driver action described): parsing the
  // text again gives the same command.
  for (const KeyBinding& b : key_bindings()) {
    if (const Command* c = std::get_if<Command>(&b.input)) {
      const ParsedLine p = parse_line(b.text);
      ASSERT_TRUE(p.command()) << b.text << ": " << p.error;
      EXPECT_EQ(p.command()->verb, c->verb) << b.text;
    } else {
      EXPECT_EQ(b.text, describe(std::get<DriverAction>(b.input)));
    }
  }
}

TEST(Keymap, MouseOrbitsAndZooms) {
  const Command d = drag_command(100, -20);
  EXPECT_STREQ(d.name(), "orbit");
  EXPECT_DOUBLE_EQ(d.vec.x, -30.0);
  EXPECT_DOUBLE_EQ(d.vec.y, -6.0);
  const Command z = scroll_command(1);
  EXPECT_STREQ(z.name(), "zoom");
  EXPECT_DOUBLE_EQ(z.factor, kZoomPerNotch);
  EXPECT_GT(scroll_command(-2).factor, 1.0);
}

TEST(Keymap, PointerLeftGrabsRightAndShiftOrbitHoverWithNoButton) {
  // The view map: the left half of a 200-pixel-wide window is the grabbable view.
  PointerMap p([](const glm::dvec2& at) -> std::optional<glm::dvec2> {
    if (at.x >= 100.0) return std::nullopt;
    return at / 100.0;
  });
  using B = PointerMap::Button;
  std::vector<Command> out;
  p.move({50, 20}, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_STREQ(out[0].name(), "hover");
  EXPECT_EQ(out[0].values, (std::vector<double>{0.5, 0.2}));
  out.clear();
  p.move({150, 20}, out);  // off the view: nothing lit
  ASSERT_EQ(out.size(), 1u);
  EXPECT_STREQ(out[0].name(), "hover");
  EXPECT_TRUE(out[0].values.empty());
  // Left: press, moves (off the view too: the drag goes on from its last point), release.
  out.clear();
  p.press(B::Left, false, {40, 40}, out);
  p.move({60, 30}, out);
  p.move({160, 30}, out);
  p.release(B::Left, {160, 30}, out);
  ASSERT_EQ(out.size(), 3u);
  for (const Command& c : out) EXPECT_STREQ(c.name(), "drag");
  EXPECT_EQ(out[0].step, static_cast<int>(GrabStep::Press));
  EXPECT_EQ(out[0].values, (std::vector<double>{0.4, 0.4}));
  EXPECT_EQ(out[1].step, static_cast<int>(GrabStep::Move));
  EXPECT_EQ(out[1].values, (std::vector<double>{0.6, 0.3}));
  EXPECT_EQ(out[2].step, static_cast<int>(GrabStep::Release));
  // A press off the view grabs nothing, and its release ends nothing.
  out.clear();
  p.press(B::Left, false, {150, 40}, out);
  p.move({155, 40}, out);
  p.release(B::Left, {155, 40}, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_STREQ(out[0].name(), "hover");
  // Right, and Shift + left: orbit by the cursor's move in pixels.
  for (const bool right : {true, false}) {
    out.clear();
    p.press(right ? B::Right : B::Left, !right, {10, 10}, out);
    p.move({20, 5}, out);
    p.release(right ? B::Right : B::Left, {20, 5}, out);
    ASSERT_EQ(out.size(), 1u) << right;
    EXPECT_STREQ(out[0].name(), "orbit");
    const Command want = drag_command(10, -5);
    EXPECT_EQ(out[0].vec, want.vec);
  }
}

TEST(Keymap, HelpRowsAreDerivedFromTheBindings) {
  std::set<std::string> seen;
  size_t does = 0;
  for (const KeyHelp& k : key_help()) does = std::max(does, k.does.size());
  // The overlay's three columns fit a 4:3 screen at the default HUD size (a long "what for" in
  // lines under one another).
  EXPECT_LE(14 + does + 2, 50u);
  for (const HudLine& l : hud_help({}, 20.0f).lines)
    EXPECT_LE(decode_utf8(l.text).size(), 76u) << l.text;
  for (const KeyHelp& k : key_help()) {
    EXPECT_LE(k.keys.size(), 13u) << k.keys;  // the help overlay's key column
    EXPECT_TRUE(seen.insert(k.keys).second) << k.keys;
  }
  for (const char* must :
       {"W / S",       "A / D",      "Q / E",    "M / Shift+M", "G",      "O / Shift+O",
        "R",           "N",          "U",        "+ / -",       "V",      "P",
        "left drag",   "right drag", "C / Home", "1 .. 9",      "0",      "Space / Enter",
        "PgDn / PgUp", "B / .",      "H / F1",   "Esc",         "Shift+P"})
    EXPECT_TRUE(seen.count(must)) << must;
  // The step sizes shown are the bindings' own: change a step and the help follows.
  const auto row = [](const std::string& keys) {
    for (const KeyHelp& k : key_help())
      if (k.keys == keys) return k.does;
    return std::string();
  };
  char turn[64];
  std::snprintf(turn, sizeof turn, "nudge x %g / %g, Shift %g / %g", kStepDegrees, -kStepDegrees,
                kFineStepDegrees, -kFineStepDegrees);
  EXPECT_EQ(row("W / S"), turn);
  EXPECT_EQ(row("M / Shift+M"), "mode next / previous");
  EXPECT_EQ(row("1 .. 9"), "scene 1 .. 9");
  EXPECT_EQ(row("P"), "screenshot (numbered)");
  EXPECT_EQ(row("Shift+P"), "record / stop");
}

// --key-table: every binding once, in table order, so that tests can press every key.
TEST(Keymap, KeyTableListingHasEveryBinding) {
  const std::string t = key_table_listing();
  size_t lines = 0;
  for (char c : t) lines += c == '\n';
  EXPECT_EQ(lines, key_bindings().size());
  EXPECT_EQ(t.rfind("W\t-\tnudge x 5\n", 0), 0u) << t.substr(0, 40);
  EXPECT_NE(t.find("\nW\tshift\tnudge x 1\n"), std::string::npos);
  EXPECT_NE(t.find("\nM\tshift\tmode previous\n"), std::string::npos);
  EXPECT_NE(t.find("\nP\t-\tscreenshot (numbered)\n"), std::string::npos);
  EXPECT_NE(t.find("\nEsc\t-\tquit\n"), std::string::npos);
}

}  // namespace
}  // namespace gd
