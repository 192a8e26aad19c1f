// The viewer's recording of what its window shows (Shift+P, or a script's `record start FILE` /
// `record stop`), through record/timed_recorder.h: frames drawn at irregular times become a
// constant 30 fps video; an encoding thread keeps the window responsive. The file is complete
// or absent (record/frame_sink.h); closing the window ends the recording and keeps it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/verbs/command.h"

namespace gd {

class TimedRecorder;

class WindowRecorder {
 public:
  WindowRecorder();
  ~WindowRecorder();  // cancels a recording not finished()

  // A `record` action: start (a file, or for the key the first free gimbal-demo-NNNN.mp4 here)
  // or stop. Frames are `width` x `height`. Returns the line for the lecturer.
  std::string act(const DriverAction& a, int width, int height, double now);
  // Hands over the frame just drawn (bottom-up RGBA) shown from `now`; "" or the line saying
  // why the recording ended (a resized window, a full disk).
  std::string frame(int width, int height, std::vector<std::uint8_t> rgba, double now);
  // While nothing is drawn: writes the repeats due by `now`; "" or why the recording ended.
  std::string idle(double now);
  // The window closes: ends the recording at `now`, keeps the file; "" or the line for it.
  std::string finish(double now);

  bool active() const;

 private:
  std::string stop(double now);
  std::unique_ptr<TimedRecorder> rec_;
  int next_number_ = 1;
};

}  // namespace gd
