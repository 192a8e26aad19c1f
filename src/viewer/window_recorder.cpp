#include "viewer/window_recorder.h"

#include <sys/stat.h>

#include <cstdio>

#include "record/frame_sink.h"
#include "record/threaded_sink.h"
#include "record/timed_recorder.h"

namespace gd {

namespace {

constexpr int kWindowFps = 30;

// The first gimbal-demo-NNNN.mp4 in the current folder that does not exist.
std::string numbered_name(int& next) {
  for (; next <= 9999; ++next) {
    char name[32];
    std::snprintf(name, sizeof name, "gimbal-demo-%04d.mp4", next);
    struct stat st;
    if (::lstat(name, &st) != 0) return name;
  }
  throw RecordError("gimbal-demo-NNNN.mp4: all 9999 names are taken here");
}

}  // namespace

WindowRecorder::WindowRecorder() = default;

WindowRecorder::~WindowRecorder() {
  if (rec_) rec_->cancel();
}

bool WindowRecorder::active() const { return rec_ && rec_->active(); }

std::string WindowRecorder::act(const DriverAction& a, int width, int height, double now) {
  if (a.stop || (a.path.empty() && active())) return stop(now);
  if (active()) return "already recording to " + rec_->path() + " (record stop ends it)";
  try {
    const std::string path = a.path.empty() ? numbered_name(next_number_) : a.path;
    // A window is sized by hand: odd sides are padded for H.264, not refused.
    SinkSpec spec{path, width, height, kWindowFps, /*pad_odd=*/true};
    rec_ = std::make_unique<TimedRecorder>(std::make_unique<ThreadedSink>(open_sink(spec)));
    return "recording the window to " + path + " (Shift+P or record stop ends it)";
  } catch (const RecordError& e) {
    rec_.reset();
    return e.what();
  }
}

std::string WindowRecorder::frame(int width, int height, std::vector<std::uint8_t> rgba,
                                  double now) {
  if (!active()) return {};
  try {
    rec_->add(width, height, std::move(rgba), now);
    return {};
  } catch (const RecordError& e) {
    rec_.reset();  // cancelled: the partial file is gone
    return e.what();
  }
}

std::string WindowRecorder::idle(double now) {
  if (!active()) return {};
  try {
    rec_->advance(now);
    return {};
  } catch (const RecordError& e) {
    rec_.reset();
    return e.what();
  }
}

std::string WindowRecorder::finish(double now) { return active() ? stop(now) : ""; }

std::string WindowRecorder::stop(double now) {
  if (!active()) return "not recording (Shift+P starts a recording)";
  const std::string path = rec_->path();
  try {
    rec_->stop(now);
    char line[64];
    std::snprintf(line, sizeof line, " (%.1f s)", rec_->seconds());
    rec_.reset();
    return "wrote " + path + line;
  } catch (const RecordError& e) {
    rec_.reset();
    return e.what();
  }
}

}  // namespace gd
