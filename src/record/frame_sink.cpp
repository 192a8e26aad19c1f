#include "record/frame_sink.h"

#include <unistd.h>

#include <atomic>

#include "record/png_folder_sink.h"
#if GIMBAL_HAVE_FFMPEG
#include "record/av_api.h"
#include "record/av_sink.h"
#endif

namespace gd {

namespace {

constexpr int kMaxSinkSide = 16384;

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool needs_even_sides(SinkKind k) { return k == SinkKind::Mp4; }

}  // namespace

SinkKind sink_kind(const std::string& path) {
  if (!path.empty() && path.back() == '/') return SinkKind::PngFolder;
  if (ends_with(path, ".mp4")) return SinkKind::Mp4;
  if (ends_with(path, ".webm")) return SinkKind::Webm;
  if (ends_with(path, ".gif")) return SinkKind::Gif;
  throw RecordError(path +
                    ": unknown recording format: the name must end in .mp4, .webm or .gif, or "
                    "in / for a folder of numbered PNGs");
}

bool have_video_encoders() { return GIMBAL_HAVE_FFMPEG != 0; }

namespace {

// Empty where FFmpeg's libraries load; else why not (the build lacks them, or this machine).
std::string video_encoders_missing() {
#if GIMBAL_HAVE_FFMPEG
  std::string why;
  if (!av_api(&why))
    return "recording video needs FFmpeg's libraries, which cannot be loaded (" + why + ")";
  return "";
#else
  return "this build has no video encoder (it was configured without FFmpeg's libavformat, "
         "libavcodec and libswscale)";
#endif
}

}  // namespace

SinkKind check_sink(const SinkSpec& spec) {
  const SinkKind kind = sink_kind(spec.path);
  if (spec.fps < 1)
    throw RecordError(spec.path + ": cannot record at " + std::to_string(spec.fps) +
                      " frames a second");
  const std::string size = std::to_string(spec.width) + "x" + std::to_string(spec.height);
  if (spec.width < 1 || spec.height < 1 || spec.width > kMaxSinkSide || spec.height > kMaxSinkSide)
    throw RecordError(spec.path + ": cannot record " + size + " frames (1 to " +
                      std::to_string(kMaxSinkSide) + " pixels a side)");
  if (needs_even_sides(kind) && !spec.pad_odd && (spec.width % 2 || spec.height % 2))
    throw RecordError(spec.path + ": H.264 in yuv420p needs an even width and height, not " + size +
                      " (try --size " + std::to_string(spec.width + spec.width % 2) + "x" +
                      std::to_string(spec.height + spec.height % 2) + ")");
  if (kind != SinkKind::PngFolder) {
    const std::string missing = video_encoders_missing();
    if (!missing.empty())
      throw RecordError(spec.path + ": " + missing + "; --record DIR/ writes numbered PNGs");
  }
  return kind;
}

void output_size(const SinkSpec& spec, int& width, int& height) {
  const bool pad = spec.pad_odd && needs_even_sides(sink_kind(spec.path));
  width = spec.width + (pad ? spec.width % 2 : 0);
  height = spec.height + (pad ? spec.height % 2 : 0);
}

void FrameSink::add_frame(const std::vector<std::uint8_t>& rgba) {
  if (done_) throw std::logic_error("FrameSink::add_frame after finish or abort");
  if (rgba.size() != static_cast<std::size_t>(spec_.width) * spec_.height * 4)
    throw std::invalid_argument("FrameSink::add_frame: " + std::to_string(rgba.size()) +
                                " bytes for a " + std::to_string(spec_.width) + "x" +
                                std::to_string(spec_.height) + " RGBA frame");
  try {
    encode(rgba);
  } catch (...) {
    abort();
    throw;
  }
  ++frames_;
}

void FrameSink::finish() {
  if (done_) throw std::logic_error("FrameSink::finish after finish or abort");
  if (frames_ == 0) {
    abort();
    throw RecordError(spec_.path + ": no frames were recorded");
  }
  try {
    close_and_rename();
  } catch (...) {
    abort();
    throw;
  }
  done_ = true;
}

void FrameSink::abort() noexcept {
  if (done_) return;
  done_ = true;
  discard();
}

std::unique_ptr<FrameSink> open_sink(const SinkSpec& spec) {
  const SinkKind kind = check_sink(spec);
  if (kind == SinkKind::PngFolder) return std::make_unique<PngFolderSink>(spec);
#if GIMBAL_HAVE_FFMPEG
  return std::make_unique<AvSink>(spec, kind);
#else
  throw std::logic_error("check_sink lets video through without FFmpeg");
#endif
}

std::string temporary_name(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(++counter);
}

}  // namespace gd
