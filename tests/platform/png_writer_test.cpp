// write_png without GL: row order, atomic replacement and the one-line errors.
#include "platform/png_writer.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "test_util.h"

namespace gd {
namespace {

using test::Image;
using test::read_png;
using test::TempDir;

// width x height, bottom-up; row y is filled with (y * 40, 255 - y * 40, x, 255) so every row and
// every column differs.
std::vector<std::uint8_t> striped(int width, int height) {
  std::vector<std::uint8_t> rgba;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      rgba.push_back(static_cast<std::uint8_t>(y * 40));
      rgba.push_back(static_cast<std::uint8_t>(255 - y * 40));
      rgba.push_back(static_cast<std::uint8_t>(x));
      rgba.push_back(255);
    }
  }
  return rgba;
}

// What write_png throws for `path`, or "" if it does not throw OutputError.
std::string output_error(const std::string& path) {
  try {
    write_png(path, 3, 4, striped(3, 4));
  } catch (const OutputError& e) {
    return e.what();
  }
  return "";
}

TEST(WritePng, FlipsBottomUpRowsExactlyOnce) {
  TempDir dir;
  const int w = 3, h = 4;
  const std::vector<std::uint8_t> bottom_up = striped(w, h);
  write_png(dir.file("rows.png"), w, h, bottom_up);

  const Image png = read_png(dir.file("rows.png"));
  ASSERT_EQ(png.width, w) << png.error;
  ASSERT_EQ(png.height, h);
  for (int row = 0; row < h; ++row) {  // PNG row 0 is the top: readback row h - 1
    for (int x = 0; x < w; ++x) {
      EXPECT_EQ(test::pixel_at(png.rgba, w, x, row), test::pixel_at(bottom_up, w, x, h - 1 - row))
          << "x " << x << " png row " << row;
    }
  }
  EXPECT_EQ(dir.files(), std::vector<std::string>{"rows.png"}) << "no temporary file left";
}

TEST(WritePng, EveryLevelDecodesToTheSamePixels) {
  TempDir dir;
  const std::vector<std::uint8_t> bottom_up = striped(37, 5);  // odd width: no row padding
  const Image reference = [&] {
    write_png(dir.file("ref.png"), 37, 5, bottom_up, 1);
    return read_png(dir.file("ref.png"));
  }();
  ASSERT_EQ(reference.width, 37) << reference.error;
  for (int level : {0, 6, 8, 9}) {
    const std::string path = dir.file("level" + std::to_string(level) + ".png");
    write_png(path, 37, 5, bottom_up, level);
    EXPECT_EQ(read_png(path).rgba, reference.rgba) << "level " << level;
  }
}

// A frame-sized image with flat areas, gradients and noise: it decodes to exactly its pixels, and
// level 1 does compress it.
TEST(WritePng, FrameSizedImageRoundTrips) {
  TempDir dir;
  const int w = 1280, h = 720;
  std::vector<std::uint8_t> bottom_up(static_cast<std::size_t>(w) * h * 4);
  std::uint32_t noise = 12345;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &bottom_up[(static_cast<std::size_t>(y) * w + x) * 4];
      noise = noise * 1664525u + 1013904223u;
      const bool flat = x < w / 2;
      p[0] = flat ? 30 : static_cast<std::uint8_t>(x);
      p[1] = flat ? 34 : static_cast<std::uint8_t>(y);
      p[2] = flat ? 46 : static_cast<std::uint8_t>(noise >> 24);
      p[3] = 255;
    }
  }
  const std::string path = dir.file("frame.png");
  write_png(path, w, h, bottom_up);
  const Image png = read_png(path);
  ASSERT_EQ(png.width, w) << png.error;
  ASSERT_EQ(png.height, h);
  for (int row = 0; row < h; ++row) {
    ASSERT_TRUE(std::equal(png.rgba.begin() + static_cast<long>(row) * w * 4,
                           png.rgba.begin() + static_cast<long>(row + 1) * w * 4,
                           bottom_up.begin() + static_cast<long>(h - 1 - row) * w * 4))
        << "png row " << row;
  }
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  EXPECT_LT(static_cast<std::size_t>(f.tellg()), bottom_up.size() / 2);
}

// The reader the tests use is strict: one changed byte anywhere, or a byte after IEND, fails it.
TEST(WritePng, StrictReaderRejectsDamagedFiles) {
  TempDir dir;
  const std::string path = dir.file("good.png");
  write_png(path, 37, 5, striped(37, 5));
  ASSERT_EQ(read_png(path).error, "");
  std::ifstream in(path, std::ios::binary);
  const std::string good((std::istreambuf_iterator<char>(in)), {});
  const auto damaged = [&](const std::string& bytes) {
    const std::string bad = dir.file("bad.png");
    std::ofstream(bad, std::ios::binary) << bytes;
    return read_png(bad).error;
  };
  const std::size_t idat = good.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  for (std::size_t at : {std::size_t{20}, idat + 6, good.size() - 20, good.size() - 2}) {
    std::string bytes = good;  // IHDR data, IDAT data, the IDAT CRC, the IEND CRC
    bytes[at] = static_cast<char>(bytes[at] ^ 0x10);
    EXPECT_NE(damaged(bytes), "") << "byte " << at << " changed";
  }
  EXPECT_NE(damaged(good + '\0'), "");
  EXPECT_NE(damaged(good.substr(0, good.size() - 1)), "");
}

TEST(WritePng, ReplacesAnExistingFile) {
  TempDir dir;
  const std::string path = dir.file("again.png");
  write_png(path, 3, 4, striped(3, 4));
  std::vector<std::uint8_t> black(2 * 2 * 4, 0);
  write_png(path, 2, 2, black);
  const Image png = read_png(path);
  EXPECT_EQ(png.width, 2) << png.error;
  EXPECT_EQ(png.rgba, black);
  EXPECT_EQ(dir.files(), std::vector<std::string>{"again.png"});
}

TEST(WritePng, MissingFolderIsOneLineOutputError) {
  const std::string path = "/tmp/gimbal-no-such-folder-" + std::to_string(getpid()) + "/x.png";
  EXPECT_EQ(output_error(path), path + ": cannot write (No such file or directory)");
}

// Tests run as root, whom permissions do not stop; a regular file as the folder stops everyone.
TEST(WritePng, FileAsFolderIsOutputErrorAndLeavesNothing) {
  TempDir dir;
  std::ofstream(dir.file("plain")) << "not a folder";
  const std::string path = dir.file("plain") + "/x.png";
  EXPECT_EQ(output_error(path), path + ": cannot write (Not a directory)");
  EXPECT_EQ(dir.files(), std::vector<std::string>{"plain"});
}

TEST(WritePng, ProcIsOutputError) {
  const std::string message = output_error("/proc/gimbal-test.png");
  EXPECT_EQ(message.rfind("/proc/gimbal-test.png: cannot write (", 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
}

// Here the temporary file is written and the rename fails: the temporary must go again.
TEST(WritePng, PathThatIsAFolderLeavesNoTemporaryFile) {
  TempDir dir;
  ASSERT_EQ(mkdir(dir.file("sub").c_str(), 0755), 0);
  const std::string message = output_error(dir.file("sub"));
  EXPECT_EQ(message, dir.file("sub") + ": cannot write (Is a directory)");
  EXPECT_EQ(dir.files(), std::vector<std::string>{"sub"});
}

TEST(WritePng, RejectsInconsistentArguments) {
  TempDir dir;
  const std::string path = dir.file("bad.png");
  EXPECT_THROW(write_png(path, 3, 4, striped(3, 3)), std::invalid_argument);
  EXPECT_THROW(write_png(path, 0, 4, {}), std::invalid_argument);
  EXPECT_THROW(write_png(path, 3, 4, striped(3, 4), 10), std::invalid_argument);
  EXPECT_THROW(write_png(path, 3, 4, striped(3, 4), -1), std::invalid_argument);
  EXPECT_TRUE(dir.files().empty());
}

}  // namespace
}  // namespace gd
