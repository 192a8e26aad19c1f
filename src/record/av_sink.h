// MP4 (H.264, libx264), WebM (VP9, libvpx) and animated GIF through FFmpeg's libraries. Compiled
// only where CMake found libavformat, libavcodec, libswscale and libavutil (GIMBAL_HAVE_FFMPEG).
//
// H.264 and VP9 get yuv420p, BT.709 limited range and tagged so, which every browser and
// presentation program plays; RGBA is converted with libswscale. A GIF gets one palette for the
// whole file (record/gif_palette.h). FFmpeg's log goes nowhere except the last error, which ends
// up in the RecordError's one line.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "record/frame_sink.h"
#include "record/gif_palette.h"

struct AVCodecContext;
struct AVFormatContext;
struct AVFrame;
struct AVPacket;
struct AVStream;
struct SwsContext;

namespace gd {

class AvSink : public FrameSink {
 public:
  // Opens the encoder and the temporary file and writes the header. Throws RecordError.
  AvSink(const SinkSpec& spec, SinkKind kind);
  ~AvSink() override;

 protected:
  void encode(const std::vector<std::uint8_t>& rgba_bottom_up) override;
  void close_and_rename() override;
  void discard() noexcept override;

 private:
  void open_encoder();
  void open_file();
  void convert(const std::uint8_t* rgba_bottom_up);
  const std::uint8_t* padded(const std::uint8_t* rgba_bottom_up);
  void send(const AVFrame* frame);  // nullptr drains
  [[noreturn]] void fail(const std::string& what, int av_error) const;
  void release() noexcept;

  SinkKind kind_;
  int width_ = 0, height_ = 0;  // of the output pictures (padded where asked)
  std::string temp_;
  AVFormatContext* format_ = nullptr;
  AVCodecContext* codec_ = nullptr;
  AVStream* stream_ = nullptr;
  AVFrame* frame_ = nullptr;
  AVPacket* packet_ = nullptr;
  SwsContext* sws_ = nullptr;
  std::unique_ptr<GifPalette> palette_;  // GIF: made from the first frame
  std::vector<std::uint8_t> pad_;        // an odd-sized frame, padded
  long long next_pts_ = 0;
  bool file_open_ = false;
  bool header_written_ = false;
};

}  // namespace gd
