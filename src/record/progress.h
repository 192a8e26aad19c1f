// The progress line of a recording on stderr ("frame 120/1035  4.0/34.5 s  12%"), redrawn in
// place a few times a second, and only when stderr is a terminal: a log or a test sees nothing.
#pragma once

#include <chrono>
#include <string>

namespace gd {

class Progress {
 public:
  Progress(std::string label, long long total_frames, int fps);
  ~Progress();  // clears an unfinished line, so that an error message starts on its own line
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void update(long long frames_done);
  void done();  // the last figures, and a newline

  // The line itself, for a test.
  static std::string line(const std::string& label, long long done, long long total, int fps);

 private:
  std::string label_;
  long long total_;
  int fps_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace gd
