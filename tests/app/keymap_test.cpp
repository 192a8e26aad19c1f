// The key table: what each key does, repeat and fine steps, and that the help overlay lists
// nothing the keymap does not do.
#include <gtest/gtest.h>

#include <set>

#include "app/keymap.h"

namespace gd {
namespace {

Command key(Key k, bool shift = false, bool repeat = false) {
  Mods m;
  m.shift = shift;
  const auto c = map_key(k, m, repeat);
  EXPECT_TRUE(c) << static_cast<int>(k);
  return c ? *c : Command{};
}

TEST(Keymap, TurningKeysNudgeInFixedAndFineSteps) {
  const struct {
    Key k;
    Axis axis;
    double sign;
  } turns[] = {{Key::W, Axis::X, 1},  {Key::S, Axis::X, -1}, {Key::A, Axis::Y, 1},
               {Key::D, Axis::Y, -1}, {Key::Q, Axis::Z, -1}, {Key::E, Axis::Z, 1}};
  for (const auto& t : turns) {
    const Command c = key(t.k);
    EXPECT_EQ(c.kind, CommandKind::Nudge);
    EXPECT_EQ(c.axis, t.axis);
    EXPECT_DOUBLE_EQ(c.degrees, t.sign * kStepDegrees);
    EXPECT_DOUBLE_EQ(key(t.k, true).degrees, t.sign * kFineStepDegrees);
    // Held down, a turning key repeats.
    EXPECT_EQ(key(t.k, false, true).kind, CommandKind::Nudge);
  }
}

TEST(Keymap, TogglesDoNotRepeat) {
  for (Key k : {Key::M, Key::G, Key::O, Key::R, Key::N, Key::B, Key::F, Key::T, Key::C, Key::P,
                Key::H, Key::F1, Key::Space, Key::L, Key::Num1, Key::Escape}) {
    EXPECT_TRUE(map_key(k, {}, false)) << static_cast<int>(k);
    EXPECT_FALSE(map_key(k, {}, true)) << static_cast<int>(k);
  }
  EXPECT_TRUE(map_key(Key::Plus, {}, true));  // HUD size repeats
  EXPECT_FALSE(map_key(Key::Unknown, {}, false));
  EXPECT_FALSE(map_key(Key::Tab, {}, false));
}

TEST(Keymap, EachKeyMakesItsCommand) {
  EXPECT_EQ(key(Key::M).kind, CommandKind::Mode);
  EXPECT_EQ(key(Key::M).step, 1);
  EXPECT_EQ(key(Key::M, true).step, -1);
  EXPECT_EQ(key(Key::G).kind, CommandKind::Frame);
  EXPECT_EQ(key(Key::G).op, SwitchOp::Toggle);
  EXPECT_EQ(key(Key::O).kind, CommandKind::Order);
  EXPECT_EQ(key(Key::O, true).step, -1);
  EXPECT_EQ(key(Key::R).kind, CommandKind::Reset);
  EXPECT_EQ(key(Key::N).kind, CommandKind::Renormalise);
  EXPECT_EQ(key(Key::B).kind, CommandKind::Orthonormalise);
  EXPECT_EQ(key(Key::F).kind, CommandKind::Follow);
  EXPECT_EQ(key(Key::T).kind, CommandKind::Trail);
  EXPECT_EQ(key(Key::Plus).kind, CommandKind::HudScale);
  EXPECT_EQ(key(Key::Minus).step, -1);
  EXPECT_EQ(key(Key::P).kind, CommandKind::Screenshot);
  EXPECT_TRUE(key(Key::P).text.empty());  // the viewer numbers it
  EXPECT_EQ(key(Key::C).kind, CommandKind::View);
  EXPECT_DOUBLE_EQ(key(Key::Home).camera.distance, Camera{}.distance);
  EXPECT_EQ(key(Key::H).kind, CommandKind::Help);
  EXPECT_EQ(key(Key::F1).kind, CommandKind::Help);
  EXPECT_EQ(key(Key::Space).kind, CommandKind::Step);
  EXPECT_EQ(key(Key::Enter).kind, CommandKind::Step);
  EXPECT_EQ(key(Key::L).step, 1);
  EXPECT_EQ(key(Key::L, true).step, -1);
  EXPECT_EQ(key(Key::Num0).repeat, 0u);
  EXPECT_EQ(key(Key::Num9).repeat, 9u);
  EXPECT_EQ(key(Key::Escape).kind, CommandKind::Quit);
}

TEST(Keymap, MouseOrbitsAndZooms) {
  const Command d = drag_command(100, -20);
  EXPECT_EQ(d.kind, CommandKind::Orbit);
  EXPECT_DOUBLE_EQ(d.camera.yaw_deg, -30.0);
  EXPECT_DOUBLE_EQ(d.camera.pitch_deg, -6.0);
  const Command z = scroll_command(1);
  EXPECT_EQ(z.kind, CommandKind::Zoom);
  EXPECT_DOUBLE_EQ(z.factor, kZoomPerNotch);
  EXPECT_GT(scroll_command(-2).factor, 1.0);
}

TEST(Keymap, HelpTableNamesEveryKeyGroupOnce) {
  std::set<std::string> seen;
  for (const KeyHelp& k : key_help()) {
    EXPECT_LE(k.keys.size(), 13u) << k.keys;      // the help overlay's key column
    EXPECT_LE(k.action.size(), 52u) << k.action;  // fits 1280x720 at the default HUD size
    if (!k.keys.empty()) {
      EXPECT_TRUE(seen.insert(k.keys).second) << k.keys;
    }
  }
  for (const char* must :
       {"W / S", "A / D", "Q / E", "M / Shift+M", "G", "O / Shift+O", "R", "N", "B", "+ / -", "P",
        "drag / wheel", "C or Home", "1 .. 9", "Space", "H or F1", "Esc"})
    EXPECT_TRUE(seen.count(must)) << must;
}

}  // namespace
}  // namespace gd
