#include "record/av_sink.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdarg>
#include <cstring>
#include <mutex>

#include "record/av_api.h"

namespace gd {

namespace {

// The libraries are opened by the first AvSink (check_sink opened them already, to say early
// when they are missing); every call goes through av().
const AvApi& av() {
  std::string why;
  const AvApi* api = av_api(&why);
  if (!api) throw RecordError("FFmpeg's libraries cannot be loaded (" + why + ")");
  return *api;
}

// FFmpeg logs through one process-wide callback. Nothing of it is printed (the program prints
// one line per problem); the last error is kept for that line.
std::mutex log_mutex;
std::string last_log_error;

void log_callback(void* avcl, int level, const char* fmt, va_list vl) {
  if (level > AV_LOG_ERROR) return;
  char line[512];
  int print_prefix = 0;
  av().av_log_format_line(avcl, level, fmt, vl, line, sizeof line, &print_prefix);
  std::string text = line;
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  const std::lock_guard<std::mutex> lock(log_mutex);
  last_log_error = text;
}

void route_ffmpeg_log() {
  static std::once_flag once;
  std::call_once(once, [] { av().av_log_set_callback(log_callback); });
}

std::string take_log_error() {
  const std::lock_guard<std::mutex> lock(log_mutex);
  std::string e;
  e.swap(last_log_error);
  return e;
}

std::string av_error_text(int e) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av().av_strerror(e, text, sizeof text);
  return text;
}

struct Choice {
  const char* muxer;
  const char* encoder;
  AVPixelFormat pixels;
};

Choice choice_for(SinkKind kind) {
  switch (kind) {
    case SinkKind::Mp4: return {"mp4", "libx264", AV_PIX_FMT_YUV420P};
    case SinkKind::Webm: return {"webm", "libvpx-vp9", AV_PIX_FMT_YUV420P};
    default: return {"gif", "gif", AV_PIX_FMT_PAL8};
  }
}

// Settings for flat-shaded, mostly still pictures: quality-targeted (crf), fast presets, since
// the renderer already keeps a core busy (figures in README, "Recording").
AVDictionary* encoder_options(SinkKind kind) {
  AVDictionary* o = nullptr;
  if (kind == SinkKind::Mp4) {
    av().av_dict_set(&o, "preset", "veryfast", 0);
    av().av_dict_set(&o, "crf", "20", 0);
  } else if (kind == SinkKind::Webm) {
    av().av_dict_set(&o, "crf", "32", 0);
    av().av_dict_set(&o, "b", "0", 0);
    // "good" at cpu-used 5 ran at 0.6x real time for 640x360 here; realtime 8 at 5.5x.
    av().av_dict_set(&o, "deadline", "realtime", 0);
    av().av_dict_set(&o, "cpu-used", "8", 0);
    av().av_dict_set(&o, "row-mt", "1", 0);
  }
  return o;
}

}  // namespace

AvSink::AvSink(const SinkSpec& spec, SinkKind kind) : FrameSink(spec), kind_(kind) {
  av();  // throws, naming the missing library, before anything is opened
  route_ffmpeg_log();
  take_log_error();
  output_size(spec, width_, height_);
  struct stat st {};
  if (::stat(spec.path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw RecordError(spec.path + ": is a folder (numbered PNGs go to --record DIR/)");
  temp_ = temporary_name(spec.path);
  try {
    open_encoder();
    open_file();
  } catch (...) {
    discard();
    throw;
  }
}

AvSink::~AvSink() {
  abort();
  release();
}

void AvSink::fail(const std::string& what, int av_error) const {
  std::string detail = take_log_error();
  if (detail.empty()) detail = av_error_text(av_error);
  throw RecordError(spec().path + ": " + what + " (" + detail + ")");
}

void AvSink::open_encoder() {
  const Choice c = choice_for(kind_);
  const AVCodec* codec = av().avcodec_find_encoder_by_name(c.encoder);
  if (!codec) throw RecordError(spec().path + ": this FFmpeg has no " + c.encoder + " encoder");
  int e = av().avformat_alloc_output_context2(&format_, nullptr, c.muxer, temp_.c_str());
  if (e < 0) fail(std::string("cannot set up the ") + c.muxer + " muxer", e);
  codec_ = av().avcodec_alloc_context3(codec);
  if (!codec_) fail("out of memory", AVERROR(ENOMEM));
  codec_->width = width_;
  codec_->height = height_;
  codec_->time_base = AVRational{1, spec().fps};
  codec_->framerate = AVRational{spec().fps, 1};
  codec_->pix_fmt = c.pixels;
  codec_->sample_aspect_ratio = AVRational{1, 1};
  if (c.pixels == AV_PIX_FMT_YUV420P) {
    codec_->color_range = AVCOL_RANGE_MPEG;
    codec_->colorspace = AVCOL_SPC_BT709;
    codec_->color_primaries = AVCOL_PRI_BT709;
    codec_->color_trc = AVCOL_TRC_BT709;
  }
  if (format_->oformat->flags & AVFMT_GLOBALHEADER) codec_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* options = encoder_options(kind_);
  e = av().avcodec_open2(codec_, codec, &options);
  av().av_dict_free(&options);
  if (e < 0)
    fail(std::string("the ") + c.encoder + " encoder refuses " + std::to_string(width_) + "x" +
             std::to_string(height_) + " at " + std::to_string(spec().fps) + " frames a second",
         e);
  frame_ = av().av_frame_alloc();
  packet_ = av().av_packet_alloc();
  if (!frame_ || !packet_) fail("out of memory", AVERROR(ENOMEM));
  frame_->format = c.pixels;
  frame_->width = width_;
  frame_->height = height_;
  if ((e = av().av_frame_get_buffer(frame_, 0)) < 0) fail("cannot allocate a frame", e);
  if (c.pixels == AV_PIX_FMT_YUV420P) {
    sws_ = av().sws_getContext(width_, height_, AV_PIX_FMT_RGBA, width_, height_,
                               AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr);
    if (!sws_) fail("libswscale cannot convert RGBA to yuv420p", AVERROR(EINVAL));
    // The rendered image is full-range sRGB; the video is BT.709 limited range, as tagged above.
    const int* bt709 = av().sws_getCoefficients(SWS_CS_ITU709);
    av().sws_setColorspaceDetails(sws_, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
  }
}

void AvSink::open_file() {
  stream_ = av().avformat_new_stream(format_, nullptr);
  if (!stream_) fail("out of memory", AVERROR(ENOMEM));
  stream_->time_base = codec_->time_base;
  stream_->avg_frame_rate = codec_->framerate;
  int e = av().avcodec_parameters_from_context(stream_->codecpar, codec_);
  if (e < 0) fail("cannot set up the stream", e);
  e = av().avio_open(&format_->pb, temp_.c_str(), AVIO_FLAG_WRITE);
  if (e < 0) throw RecordError(spec().path + ": cannot write (" + av_error_text(e) + ")");
  file_open_ = true;
  AVDictionary* options = nullptr;
  // The index goes to the front, so that a browser starts playing before the whole file is in.
  if (kind_ == SinkKind::Mp4) av().av_dict_set(&options, "movflags", "+faststart", 0);
  e = av().avformat_write_header(format_, &options);
  av().av_dict_free(&options);
  if (e < 0) fail("cannot write the header", e);
  header_written_ = true;
}

const std::uint8_t* AvSink::padded(const std::uint8_t* rgba) {
  const int w = spec().width, h = spec().height;
  if (width_ == w && height_ == h) return rgba;
  // Bottom-up rows: the added bottom row is row 0, a copy of the picture's bottom row; the added
  // right column repeats the last one.
  pad_.resize(static_cast<std::size_t>(width_) * height_ * 4);
  const int added_rows = height_ - h;
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* src =
        rgba + static_cast<std::size_t>(y < added_rows ? 0 : y - added_rows) * w * 4;
    std::uint8_t* dst = pad_.data() + static_cast<std::size_t>(y) * width_ * 4;
    std::memcpy(dst, src, static_cast<std::size_t>(w) * 4);
    if (width_ > w)
      std::memcpy(dst + static_cast<std::size_t>(w) * 4, src + static_cast<std::size_t>(w - 1) * 4,
                  4);
  }
  return pad_.data();
}

void AvSink::convert(const std::uint8_t* rgba) {
  const int e = av().av_frame_make_writable(frame_);
  if (e < 0) fail("cannot allocate a frame", e);
  if (kind_ == SinkKind::Gif) {
    if (!palette_)
      palette_ = std::make_unique<GifPalette>(
          GifPalette::from_pixels(rgba, static_cast<std::size_t>(width_) * height_));
    palette_->map_image(rgba, width_, height_, frame_->data[0], frame_->linesize[0]);
    std::memcpy(frame_->data[1], palette_->argb().data(),
                sizeof(std::uint32_t) * GifPalette::kSize);
    return;
  }
  // Bottom-up rows: start at the top row and step backwards.
  const std::uint8_t* planes[1] = {rgba + static_cast<std::size_t>(height_ - 1) * width_ * 4};
  const int strides[1] = {-width_ * 4};
  av().sws_scale(sws_, planes, strides, 0, height_, frame_->data, frame_->linesize);
}

void AvSink::encode(const std::vector<std::uint8_t>& rgba) {
  convert(padded(rgba.data()));
  frame_->pts = next_pts_++;
  send(frame_);
}

void AvSink::send(const AVFrame* frame) {
  int e = av().avcodec_send_frame(codec_, frame);
  if (e < 0) fail("the encoder failed", e);
  for (;;) {
    e = av().avcodec_receive_packet(codec_, packet_);
    if (e == AVERROR(EAGAIN) || e == AVERROR_EOF) return;
    if (e < 0) fail("the encoder failed", e);
    if (packet_->duration == 0) packet_->duration = 1;  // one frame, in the codec's time base
    av().av_packet_rescale_ts(packet_, codec_->time_base, stream_->time_base);
    packet_->stream_index = stream_->index;
    e = av().av_interleaved_write_frame(format_, packet_);
    if (e < 0) throw RecordError(spec().path + ": cannot write (" + av_error_text(e) + ")");
  }
}

void AvSink::close_and_rename() {
  send(nullptr);
  int e = av().av_write_trailer(format_);
  header_written_ = false;
  if (e >= 0) {
    av().avio_flush(format_->pb);
    e = format_->pb->error;
  }
  if (e < 0) throw RecordError(spec().path + ": cannot write (" + av_error_text(e) + ")");
  e = av().avio_closep(&format_->pb);
  file_open_ = false;
  if (e < 0) throw RecordError(spec().path + ": cannot write (" + av_error_text(e) + ")");
  release();
  if (::rename(temp_.c_str(), spec().path.c_str()) != 0)
    throw RecordError(spec().path + ": cannot write (" + std::strerror(errno) + ")");
  temp_.clear();
}

void AvSink::release() noexcept {
  if (file_open_ && format_) av().avio_closep(&format_->pb);
  file_open_ = false;
  av().avformat_free_context(format_);
  format_ = nullptr;
  stream_ = nullptr;
  av().avcodec_free_context(&codec_);
  av().av_frame_free(&frame_);
  av().av_packet_free(&packet_);
  av().sws_freeContext(sws_);
  sws_ = nullptr;
  palette_.reset();
}

void AvSink::discard() noexcept {
  // FFmpeg 5.1's GIF muxer holds the last packet until its trailer (it has no deinit), so an
  // aborted GIF gets a trailer too, into the file that is removed next; other muxers need none.
  if (kind_ == SinkKind::Gif && header_written_ && file_open_) av().av_write_trailer(format_);
  header_written_ = false;
  release();
  if (!temp_.empty()) ::unlink(temp_.c_str());
  temp_.clear();
}

}  // namespace gd
