// Frame sinks (record/frame_sink.h): checks before any file, the PNG folder, and (where the build
// has FFmpeg) the video sinks' temporary file, abort and refusal paths. No GL.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>
#include <vector>

#include "record/frame_sink.h"
#include "record/png_folder_sink.h"
#include "record/threaded_sink.h"
#include "record/timed_recorder.h"
#include "test_util.h"
#if GIMBAL_HAVE_FFMPEG
#include "record/av_sink.h"
extern "C" {
#include <libavformat/avformat.h>
}
#endif

namespace gd {
namespace {

using test::TempDir;

std::string error_of(const SinkSpec& s) {
  try {
    check_sink(s);
  } catch (const RecordError& e) {
    return e.what();
  }
  return "";
}

SinkSpec spec(const std::string& path, int w = 64, int h = 36, int fps = 30) {
  SinkSpec s;
  s.path = path;
  s.width = w;
  s.height = h;
  s.fps = fps;
  return s;
}

// A bottom-up test picture: pixel (x, row) = (x, row, frame, 255).
std::vector<std::uint8_t> picture(int w, int h, int frame) {
  std::vector<std::uint8_t> p(static_cast<size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* q = &p[(static_cast<size_t>(y) * w + x) * 4];
      q[0] = static_cast<std::uint8_t>(x * 4);
      q[1] = static_cast<std::uint8_t>(y * 4);
      q[2] = static_cast<std::uint8_t>(frame * 20);
      q[3] = 255;
    }
  return p;
}

bool exists(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0;
}

TEST(Sink, KindsFromTheName) {
  EXPECT_EQ(sink_kind("a.mp4"), SinkKind::Mp4);
  EXPECT_EQ(sink_kind("a.webm"), SinkKind::Webm);
  EXPECT_EQ(sink_kind("a.gif"), SinkKind::Gif);
  EXPECT_EQ(sink_kind("frames/"), SinkKind::PngFolder);
  EXPECT_EQ(error_of(spec("a.avi")),
            "a.avi: unknown recording format: the name must end in .mp4, .webm or .gif, or in / "
            "for a folder of numbered PNGs");
  EXPECT_NE(error_of(spec(".mp4")), "");  // no name before the ending
  EXPECT_NE(error_of(spec("frames")), "");
}

TEST(Sink, ChecksBeforeAnyFile) {
  EXPECT_EQ(error_of(spec("a.mp4", 65, 36)),
            "a.mp4: H.264 in yuv420p needs an even width and height, not 65x36 (try --size 66x36)");
  EXPECT_EQ(error_of(spec("a.mp4", 64, 36, 0)), "a.mp4: cannot record at 0 frames a second");
  EXPECT_EQ(error_of(spec("d/", 0, 36)),
            "d/: cannot record 0x36 frames (1 to 16384 pixels a side)");
  EXPECT_EQ(error_of(spec("d/", 65, 37)), "");  // PNGs and GIFs take any size
  SinkSpec padded = spec("a.mp4", 65, 37);
  padded.pad_odd = true;
  int w = 0, h = 0;
  output_size(padded, w, h);
  EXPECT_EQ(w, 66);
  EXPECT_EQ(h, 38);
  if (have_video_encoders()) {
    EXPECT_EQ(error_of(padded), "");
    EXPECT_EQ(error_of(spec("a.gif", 65, 37)), "");
  } else {
    EXPECT_NE(error_of(spec("a.mp4")).find("this build has no video encoder"), std::string::npos);
  }
}

TEST(PngFolderSink, FramesAppearOnlyWhenFinished) {
  TempDir t;
  const std::string dir = t.file("frames");
  auto sink = open_sink(spec(dir + "/", 8, 4));
  for (int k = 0; k < 3; ++k) sink->add_frame(picture(8, 4, k));
  EXPECT_FALSE(exists(dir));
  ASSERT_EQ(t.files().size(), 1u);  // the temporary folder
  sink->finish();
  EXPECT_EQ(t.files(), std::vector<std::string>{"frames"});
  for (int k = 0; k < 3; ++k) {
    const test::Image img = test::read_png(dir + "/" + PngFolderSink::frame_name(k + 1));
    ASSERT_EQ(img.width, 8);
    // PNG rows are top-down: the first stored row is the picture's top (bottom-up row 3).
    EXPECT_EQ(img.rgba[1], 12);
    EXPECT_EQ(img.rgba[2], k * 20);
  }
  EXPECT_EQ(PngFolderSink::frame_name(1), "frame-000001.png");
  std::filesystem::remove_all(dir);
}

TEST(PngFolderSink, AbortLeavesNothing) {
  TempDir t;
  {
    auto sink = open_sink(spec(t.file("frames") + "/", 8, 4));
    sink->add_frame(picture(8, 4, 0));
  }  // destroyed unfinished
  EXPECT_TRUE(t.files().empty());
}

TEST(PngFolderSink, AnEmptyFolderIsReplacedAFullOneRefused) {
  TempDir t;
  const std::string dir = t.file("frames");
  ASSERT_EQ(::mkdir(dir.c_str(), 0777), 0);
  auto sink = open_sink(spec(dir + "/", 8, 4));
  sink->add_frame(picture(8, 4, 0));
  sink->finish();
  try {
    open_sink(spec(dir + "/", 8, 4));
    FAIL() << "a folder with frames in it was accepted";
  } catch (const RecordError& e) {
    EXPECT_EQ(std::string(e.what()), dir +
                                         "/: the folder is not empty (the frames would mix with "
                                         "what is there)");
  }
  std::filesystem::remove_all(dir);
}

TEST(Sink, NoFramesIsAnError) {
  TempDir t;
  auto sink = open_sink(spec(t.file("frames") + "/", 8, 4));
  EXPECT_THROW(sink->finish(), RecordError);
  EXPECT_TRUE(t.files().empty());
}

TEST(Sink, AWrongFrameSizeIsRefused) {
  TempDir t;
  auto sink = open_sink(spec(t.file("frames") + "/", 8, 4));
  EXPECT_THROW(sink->add_frame(picture(8, 3, 0)), std::invalid_argument);
}

#if GIMBAL_HAVE_FFMPEG

// Width, height and frame count of a video, read back with libavformat.
struct Probe {
  int width = 0, height = 0;
  long long frames = 0;
};

Probe probe(const std::string& path) {
  Probe p;
  AVFormatContext* f = nullptr;
  if (avformat_open_input(&f, path.c_str(), nullptr, nullptr) < 0) return p;
  if (avformat_find_stream_info(f, nullptr) >= 0 && f->nb_streams == 1) {
    p.width = f->streams[0]->codecpar->width;
    p.height = f->streams[0]->codecpar->height;
    AVPacket* pkt = av_packet_alloc();
    while (av_read_frame(f, pkt) >= 0) {
      ++p.frames;
      av_packet_unref(pkt);
    }
    av_packet_free(&pkt);
  }
  avformat_close_input(&f);
  return p;
}

TEST(AvSink, EachFormatWritesItsFramesUnderATemporaryName) {
  for (const char* name : {"a.mp4", "a.webm", "a.gif"}) {
    TempDir t;
    auto sink = open_sink(spec(t.file(name), 64, 36, 10));
    for (int k = 0; k < 12; ++k) sink->add_frame(picture(64, 36, k));
    EXPECT_FALSE(exists(t.file(name))) << name;
    ASSERT_EQ(t.files().size(), 1u) << name;
    EXPECT_NE(t.files()[0].find(std::string(name) + ".tmp-"), std::string::npos);
    sink->finish();
    EXPECT_EQ(t.files(), std::vector<std::string>{name});
    const Probe p = probe(t.file(name));
    EXPECT_EQ(p.width, 64) << name;
    EXPECT_EQ(p.height, 36) << name;
    EXPECT_EQ(p.frames, 12) << name;
  }
}

TEST(AvSink, OddSizesArePaddedWhereAsked) {
  TempDir t;
  SinkSpec s = spec(t.file("a.mp4"), 65, 37, 10);
  s.pad_odd = true;
  auto sink = open_sink(s);
  for (int k = 0; k < 3; ++k) sink->add_frame(picture(65, 37, k));
  sink->finish();
  const Probe p = probe(t.file("a.mp4"));
  EXPECT_EQ(p.width, 66);
  EXPECT_EQ(p.height, 38);
}

TEST(AvSink, AbortRemovesThePartialFile) {
  TempDir t;
  {
    auto sink = open_sink(spec(t.file("a.mp4")));
    for (int k = 0; k < 40; ++k) sink->add_frame(picture(64, 36, k));
    sink->abort();
    EXPECT_TRUE(t.files().empty());
  }
  EXPECT_TRUE(t.files().empty());
}

TEST(AvSink, AnEncoderThatRefusesTheSizeLeavesNoFile) {
  // check_sink would refuse this size first; past it, libx264 itself says no.
  TempDir t;
  try {
    AvSink sink(spec(t.file("a.mp4"), 65, 36), SinkKind::Mp4);
    FAIL() << "libx264 took 65x36 in yuv420p";
  } catch (const RecordError& e) {
    const std::string what = e.what();
    EXPECT_EQ(
        what.rfind(t.file("a.mp4") + ": the libx264 encoder refuses 65x36 at 30 frames a second (",
                   0),
        0u)
        << what;
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
  EXPECT_TRUE(t.files().empty());
}

TEST(AvSink, AnUnwritableFolderIsOneLine) {
  TempDir t;
  try {
    open_sink(spec(t.file("no/such/a.mp4")));
    FAIL();
  } catch (const RecordError& e) {
    EXPECT_EQ(std::string(e.what()),
              t.file("no/such/a.mp4") + ": cannot write (No such file or directory)");
  }
}

TEST(AvSink, AWindowRecordingLastsAsLongAsItRan) {
  // The viewer's composition: irregular window frames, an odd window size, the encoding thread.
  TempDir t;
  SinkSpec s = spec(t.file("window.mp4"), 63, 35, 10);
  s.pad_odd = true;
  TimedRecorder rec(std::make_unique<ThreadedSink>(open_sink(s)));
  const double times[] = {100.0, 100.03, 100.5, 100.52, 101.7};
  int k = 0;
  for (const double at : times) rec.add(63, 35, picture(63, 35, k++), at);
  rec.advance(101.9);
  rec.stop(102.0);  // 2 s at 10 fps
  const Probe p = probe(t.file("window.mp4"));
  EXPECT_EQ(p.frames, 20);
  EXPECT_EQ(p.width, 64);
  EXPECT_EQ(p.height, 36);
  EXPECT_EQ(t.files(), std::vector<std::string>{"window.mp4"});
}

TEST(AvSink, AFolderByTheNameIsRefused) {
  TempDir t;
  ASSERT_EQ(::mkdir(t.file("a.mp4").c_str(), 0777), 0);
  EXPECT_THROW(open_sink(spec(t.file("a.mp4"))), RecordError);
  ::rmdir(t.file("a.mp4").c_str());
}

#endif

}  // namespace
}  // namespace gd
