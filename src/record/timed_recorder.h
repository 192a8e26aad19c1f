// Recording what a window shows (the viewer's `record start|stop FILE` and its key). A window
// draws at irregular times: only when something changed, and not at all while the demo is idle;
// a video has a constant frame rate. So each window frame carries the time it appeared, and the
// recorder turns that into constant-rate frames:
//
// - Timestamps are seconds on one monotonic clock (glfwGetTime() in the viewer), never going
//   back; the first frame's timestamp is time 0 of the recording.
// - Output frame k, shown from k / fps, is the latest window frame stamped at or before k / fps:
//   a window frame is repeated until the next one arrives, and one that is replaced before the
//   next output time is dropped.
// - Only the latest window frame is kept (memory: one frame, plus the encoder's own).
// - The repeats of a frame are written when the next frame arrives, or on advance(now): call
//   that now and then while the window is idle, so that a long pause does not turn into one long
//   burst of encoding at the next redraw.
// - stop(now) shows the latest frame up to `now`, then finishes the file (rename).
//
// The window size is fixed when the recording starts (open the sink with pad_odd = true: a user
// sizes a window by hand, and H.264 needs even sides); a frame of another size ends the
// recording with a RecordError (the file is removed). Wrap the sink in a ThreadedSink
// (record/threaded_sink.h) so that encoding does not hold up the window's redraws:
//
//   SinkSpec spec{path, width, height, 30, /*pad_odd=*/true};
//   TimedRecorder rec(std::make_unique<ThreadedSink>(open_sink(spec)));
//   ... after each redraw: rec.add(width, height, target.read(), glfwGetTime());
//   ... while idle, every half second or so: rec.advance(glfwGetTime());
//   ... on `record stop`: rec.stop(glfwGetTime());
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "record/frame_sink.h"

namespace gd {

class TimedRecorder {
 public:
  explicit TimedRecorder(std::unique_ptr<FrameSink> sink);
  ~TimedRecorder();  // cancels, unless stopped

  // A window frame (RGBA, bottom-up, as Offscreen::read_rgba gives it) shown from time t.
  // Throws RecordError (the recording is then cancelled).
  void add(int width, int height, std::vector<std::uint8_t> rgba, double t);
  // Writes the frames due before t (repeats of the latest frame). Throws RecordError.
  void advance(double t);
  // Ends the recording at time t and finishes the file. Throws RecordError.
  void stop(double t);
  // Removes the recording. Safe at any time.
  void cancel() noexcept;

  bool active() const { return sink_ && !sink_->done(); }
  double seconds() const;  // of video written so far
  const std::string& path() const { return sink_->spec().path; }

 private:
  double slot_time(long long k) const { return start_ + static_cast<double>(k) / fps_; }
  void emit_before(double t);

  std::unique_ptr<FrameSink> sink_;
  int fps_;
  std::vector<std::uint8_t> latest_;
  bool started_ = false;
  double start_ = 0.0;
  double last_t_ = 0.0;
  long long written_ = 0;
};

}  // namespace gd
