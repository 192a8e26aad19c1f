// The viewer's parts that need no display: GLFW key codes -> Key, the screenshot files, and the
// frame clock and counter.
#include <gtest/gtest.h>

#include <GLFW/glfw3.h>

#include <filesystem>
#include <fstream>

#include "viewer/frame_clock.h"
#include "viewer/glfw_input.h"
#include "viewer/screenshot.h"

namespace gd {
namespace {

TEST(GlfwKeys, Translate) {
  EXPECT_EQ(key_from_glfw(GLFW_KEY_W), Key::W);
  EXPECT_EQ(key_from_glfw(GLFW_KEY_A), Key::A);
  EXPECT_EQ(key_from_glfw(GLFW_KEY_Z), Key::Z);
  EXPECT_EQ(key_from_glfw(GLFW_KEY_0), Key::Num0);
  EXPECT_EQ(key_from_glfw(GLFW_KEY_KP_5), Key::Num5);
  EXPECT_EQ(key_from_glfw(GLFW_KEY_EQUAL), Key::Plus);
  EXPECT_EQ(key_from_glfw(GLFW_KEY_KP_ADD), Key::Plus);
  EXPECT_EQ(key_from_glfw(GLFW_KEY_KP_SUBTRACT), Key::Minus);
  EXPECT_EQ(key_from_glfw(GLFW_KEY_ESCAPE), Key::Escape);
  EXPECT_EQ(key_from_glfw(GLFW_KEY_F1), Key::F1);
  EXPECT_EQ(key_from_glfw(GLFW_KEY_F2), Key::Unknown);
  EXPECT_TRUE(mods_from_glfw(GLFW_MOD_SHIFT).shift);
  EXPECT_FALSE(mods_from_glfw(GLFW_MOD_CONTROL).shift);
}

class Screenshots : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("gimbal-shots-" + std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
  std::vector<std::uint8_t> px_ = std::vector<std::uint8_t>(4 * 4 * 4, 200);
};

TEST_F(Screenshots, NumberedAndNeverOverwriting) {
  std::ofstream(dir_ / "gimbal-demo-0001.png") << "someone else's";
  std::ofstream(dir_ / "gimbal-demo-0003.png") << "another";
  int hint = 1;
  EXPECT_EQ(save_numbered_png(dir_.string(), "gimbal-demo", 4, 4, px_, hint),
            (dir_ / "gimbal-demo-0002.png").string());
  EXPECT_EQ(hint, 3);
  EXPECT_EQ(save_numbered_png(dir_.string(), "gimbal-demo", 4, 4, px_, hint),
            (dir_ / "gimbal-demo-0004.png").string());
  std::ifstream first(dir_ / "gimbal-demo-0001.png");
  std::string text;
  std::getline(first, text);
  EXPECT_EQ(text, "someone else's");
  EXPECT_GT(std::filesystem::file_size(dir_ / "gimbal-demo-0002.png"), 8u);
  // Nothing else is left behind: no temporary files.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir_)) files += e.is_regular_file();
  EXPECT_EQ(files, 4);
}

TEST_F(Screenshots, AnUnwritableFolderIsAnOutputError) {
  int hint = 1;
  EXPECT_THROW(save_numbered_png((dir_ / "missing").string(), "gimbal-demo", 4, 4, px_, hint),
               std::runtime_error);
}

constexpr double kTick = 1.0 / 60.0;

TEST(FrameClock, OneTickPerFrameOnTheTickGridDespiteJitter) {
  FrameClock clock(60, 0.25);
  EXPECT_EQ(clock.take(10.0), 0);  // starts the clock
  EXPECT_NEAR(clock.until_next(10.0), kTick / 2, 1e-9);
  long long total = 0;
  for (int k = 1; k <= 120; ++k) {
    // A vsync'd swap returns up to 4 ms either side of the boundary.
    const double jitter = ((k * 7) % 9 - 4) * 1e-3;
    const long long t = clock.take(10.0 + k * kTick + jitter);
    EXPECT_EQ(t, 1) << "frame " << k;
    total += t;
  }
  EXPECT_EQ(total, 120);
}

TEST(FrameClock, WaitsOnlyForWhatIsLeftOfTheTick) {
  FrameClock clock(60, 0.25);
  clock.take(0.0);
  EXPECT_EQ(clock.take(0.6 * kTick), 1);  // the frame is due: drawn, say, for 10 ms
  const double after_draw = 0.6 * kTick + 0.010;
  EXPECT_NEAR(clock.until_next(after_draw), 1.5 * kTick - after_draw, 1e-9);
  EXPECT_EQ(clock.until_next(5.0), 0.0);  // late: no wait, never negative
  EXPECT_EQ(clock.take(1.2 * kTick), 0);  // an event woke the loop early: no tick yet
}

TEST(FrameClock, SlowFramesGetEveryTickAndStallsAreCut) {
  FrameClock clock(60, 0.25);
  clock.take(0.0);
  long long total = 0;
  for (int k = 1; k <= 40; ++k) {  // 25 ms frames for one second
    const long long t = clock.take(k * 0.025);
    EXPECT_GE(t, 1);
    EXPECT_LE(t, 2);
    total += t;
  }
  EXPECT_EQ(total, 60);
  EXPECT_EQ(clock.take(3.0), 15);         // a 2 s stall counts as 0.25 s
  EXPECT_EQ(clock.take(3.0 + kTick), 1);  // and time goes on from there
  clock.stop();
  EXPECT_FALSE(clock.running());
  EXPECT_EQ(clock.take(9.0), 0);  // a new animation starts its own clock
}

TEST(FrameStats, CountsFramesAndGaps) {
  FrameStats stats;
  for (int k = 0; k < 61; ++k) stats.presented(2.0 + k * kTick + (k == 30 ? 0.005 : 0.0));
  const std::string line = stats.finish();
  EXPECT_EQ(line.rfind("frames 61 in 1.00 s: 60.0 per second, gaps ms median 16.7 max 21.7", 0), 0u)
      << line;
  EXPECT_EQ(stats.finish(), "");  // finished: the next run starts empty
  stats.presented(5.0);
  EXPECT_EQ(stats.finish(), "");  // one frame has no rate
}

}  // namespace
}  // namespace gd
