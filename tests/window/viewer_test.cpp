// The viewer's parts that need no display: GLFW key codes -> Key, the screenshot files, and the
// frame clock and counter.
#include <gtest/gtest.h>
#include <unistd.h>

#include <GLFW/glfw3.h>

#include <atomic>
#include <chrono>
#include <climits>
#include <filesystem>
#include <fstream>
#include <thread>

#include "viewer/file_watch.h"
#include "viewer/frame_clock.h"
#include "viewer/glfw_input.h"
#include "viewer/render_size.h"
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
    // The process id too: ctest runs each test in its own process, several at once, and the
    // fixture's address alone repeats between them (it did under ASan: one removed another's).
    dir_ = std::filesystem::temp_directory_path() /
           ("gimbal-shots-" + std::to_string(::getpid()) + "-" +
            std::to_string(reinterpret_cast<std::uintptr_t>(this)));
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

TEST(RenderSize, TheWindowsOwnSizeWhereItFits) {
  const RenderSize r = render_size(1280, 720, 8192);
  EXPECT_EQ(r.width, 1280);
  EXPECT_EQ(r.height, 720);
  EXPECT_FALSE(r.scaled);
  EXPECT_EQ(render_size(1, 1, 8192).width, 1);
  EXPECT_EQ(render_size(8192, 8192, 8192).width, 8192);
  EXPECT_FALSE(render_size(8192, 8192, 8192).scaled);
}

TEST(RenderSize, MinimisedDrawsNothing) {
  EXPECT_TRUE(render_size(0, 0, 8192).empty());
  EXPECT_TRUE(render_size(0, 720, 8192).empty());
  EXPECT_TRUE(render_size(1280, -1, 8192).empty());
}

TEST(RenderSize, LargerThanTheLimitKeepsTheShape) {
  const RenderSize sq = render_size(9000, 9000, 8192);
  EXPECT_EQ(sq.width, 8192);
  EXPECT_EQ(sq.height, 8192);
  EXPECT_TRUE(sq.scaled);
  const RenderSize wide = render_size(16000, 9000, 8192);  // two monitors side by side
  EXPECT_EQ(wide.width, 8192);
  EXPECT_EQ(wide.height, 4608);
  const RenderSize strip = render_size(32767, 1, 4096);  // X11's largest window, one row
  EXPECT_EQ(strip.width, 4096);
  EXPECT_EQ(strip.height, 1);
  const RenderSize hidpi = render_size(5120, 2880, 4096);  // a 2x framebuffer on a small GL
  EXPECT_EQ(hidpi.width, 4096);
  EXPECT_EQ(hidpi.height, 2304);
}

TEST(RenderSize, TheSmallestLimitBindsAndIsNamed) {
  RenderLimits l;
  l.max_renderbuffer = 16384;
  l.max_texture = 4096;
  l.max_viewport = 16384;
  l.cap = 8192;
  EXPECT_EQ(l.max_side(), 4096);
  EXPECT_EQ(l.why(l.max_side()), "GL_MAX_TEXTURE_SIZE 4096");
  l.max_texture = 16384;
  EXPECT_EQ(l.max_side(), 8192);
  EXPECT_EQ(l.why(l.max_side()), "at most 8192 pixels a side");
  l.max_viewport = 2048;
  EXPECT_EQ(l.why(l.max_side()), "GL_MAX_VIEWPORT_DIMS 2048");
  EXPECT_EQ(RenderLimits{}.max_side(), INT_MAX);  // no limit known
}

TEST_F(Screenshots, AFailedWriteNamesTheScreenshotNotTheTemporaryFile) {
  int hint = 3;
  try {
    save_numbered_png((dir_ / "missing").string(), "gimbal-demo", 4, 4, px_, hint);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), (dir_ / "missing" / "gimbal-demo-0003.png").string() +
                                         ": cannot write (No such file or directory)");
  }
}

// Waits up to 3 s for the watch to report something.
FileWatch::Change next_change(FileWatch& w) {
  for (int i = 0; i < 300; ++i) {
    if (const FileWatch::Change c = w.take(); c != FileWatch::Change::None) return c;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return FileWatch::Change::None;
}

TEST_F(Screenshots, FileWatchReportsAReplacedAndARemovedFile) {
  const std::string path = (dir_ / "model.glb").string();
  std::ofstream(path) << "first";
  std::atomic<int> wakes{0};
  FileWatch w(
      path, [&] { ++wakes; }, 0.02);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(w.take(), FileWatch::Change::None);  // untouched: nothing to report
  std::ofstream(dir_ / "new.glb") << "second, longer";
  std::filesystem::rename(dir_ / "new.glb", path);  // as an exporter saves
  EXPECT_EQ(next_change(w), FileWatch::Change::Changed);
  EXPECT_GE(wakes.load(), 1);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(w.take(), FileWatch::Change::None);  // reported once
  std::filesystem::remove(path);
  EXPECT_EQ(next_change(w), FileWatch::Change::Gone);
}

}  // namespace
}  // namespace gd
