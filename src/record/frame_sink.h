// Where recorded frames go: a video file (H.264 in MP4, VP9 in WebM, an animated GIF, through
// FFmpeg's libraries where the build has them) or a folder of numbered PNGs (no FFmpeg needed).
// Frames are streamed: each one goes to the encoder as it is added, so memory stays flat however
// long the recording is. The output is complete or absent: everything is written under a
// temporary name beside the path and renamed onto it by finish().
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace gd {

// One line, "PATH: problem" (the recording is then gone: no file, no temporary file).
class RecordError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class SinkKind { Mp4, Webm, Gif, PngFolder };

struct SinkSpec {
  std::string path;  // OUT.mp4, OUT.webm, OUT.gif, or DIR/ (a trailing slash: numbered PNGs)
  int width = 0;     // of the frames handed to add_frame
  int height = 0;
  int fps = 30;  // frame n is shown from n / fps seconds
  // H.264 in yuv420p needs even sides. false: an odd side is refused (headless, where --size
  // picks the size). true: the frames are padded by one column (right) or row (bottom) that
  // repeats the edge, and the file is that much bigger (a window the user sized by hand).
  bool pad_odd = false;
};

// The kind a path asks for, from its ending; RecordError for anything else.
SinkKind sink_kind(const std::string& path);

// Everything that can be checked without touching a file: the kind, the size for that kind, an
// fps of at least 1 (the command line allows 1 to 240), and whether this build has the encoder
// it needs. Throws RecordError.
SinkKind check_sink(const SinkSpec& spec);

// Whether this build has FFmpeg's libraries (MP4, WebM, GIF); PNG folders need none.
bool have_video_encoders();

// The size of the pictures in the output (the frame size, or one more where pad_odd pads).
void output_size(const SinkSpec& spec, int& width, int& height);

class FrameSink {
 public:
  explicit FrameSink(SinkSpec spec) : spec_(std::move(spec)) {}
  virtual ~FrameSink() = default;
  FrameSink(const FrameSink&) = delete;
  FrameSink& operator=(const FrameSink&) = delete;

  // One frame: width * height * 4 bytes, RGBA, rows bottom-up (as Offscreen::read_rgba gives
  // them). Throws std::invalid_argument for a wrong size, RecordError when the output fails (the
  // sink has then aborted itself).
  void add_frame(const std::vector<std::uint8_t>& rgba_bottom_up);
  // Drains the encoder and renames the temporary output onto the path. Throws RecordError (the
  // sink has then aborted itself). Needs at least one frame.
  void finish();
  // Removes the temporary output. Safe to call at any time and more than once; destroying a sink
  // that was not finished aborts it.
  void abort() noexcept;

  const SinkSpec& spec() const { return spec_; }
  long long frames() const { return frames_; }
  bool done() const { return done_; }

 protected:
  virtual void encode(const std::vector<std::uint8_t>& rgba_bottom_up) = 0;
  virtual void close_and_rename() = 0;
  virtual void discard() noexcept = 0;

 private:
  SinkSpec spec_;
  long long frames_ = 0;
  bool done_ = false;  // finished or aborted
};

// Checks the spec (check_sink), then creates the temporary output beside the path. Throws
// RecordError: "PATH: cannot write (REASON)", "PATH: the libx264 encoder refuses ...", ...
std::unique_ptr<FrameSink> open_sink(const SinkSpec& spec);

// "PATH.tmp-PID-N": a name beside `path` that no other process or sink uses.
std::string temporary_name(const std::string& path);

}  // namespace gd
