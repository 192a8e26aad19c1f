// The viewer's parts that need no display: GLFW key codes -> Key, and the screenshot files.
#include <gtest/gtest.h>

#include <GLFW/glfw3.h>

#include <filesystem>
#include <fstream>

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

}  // namespace
}  // namespace gd
