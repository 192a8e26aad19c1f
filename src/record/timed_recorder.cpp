#include "record/timed_recorder.h"

#include <algorithm>

namespace gd {

TimedRecorder::TimedRecorder(std::unique_ptr<FrameSink> sink)
    : sink_(std::move(sink)), fps_(sink_->spec().fps) {}

TimedRecorder::~TimedRecorder() { cancel(); }

void TimedRecorder::add(int width, int height, std::vector<std::uint8_t> rgba, double t) {
  const SinkSpec& spec = sink_->spec();
  if (width != spec.width || height != spec.height) {
    cancel();
    throw RecordError(spec.path + ": the window changed size while recording (" +
                      std::to_string(spec.width) + "x" + std::to_string(spec.height) + " to " +
                      std::to_string(width) + "x" + std::to_string(height) +
                      "); the recording was removed");
  }
  if (!started_) {
    started_ = true;
    start_ = last_t_ = t;
  }
  emit_before(t);
  latest_ = std::move(rgba);
}

void TimedRecorder::advance(double t) {
  if (started_) emit_before(t);
}

void TimedRecorder::emit_before(double t) {
  last_t_ = std::max(last_t_, t);  // a clock that stepped back counts as standing still
  while (slot_time(written_) < last_t_) {
    sink_->add_frame(latest_);
    ++written_;
  }
}

void TimedRecorder::stop(double t) {
  if (!started_) {
    cancel();
    throw RecordError(sink_->spec().path + ": nothing was drawn while recording");
  }
  emit_before(t);
  if (written_ == 0) {  // stopped within one frame time of the start: keep that one frame
    sink_->add_frame(latest_);
    ++written_;
  }
  sink_->finish();
}

void TimedRecorder::cancel() noexcept {
  if (sink_) sink_->abort();
}

double TimedRecorder::seconds() const { return static_cast<double>(written_) / fps_; }

}  // namespace gd
