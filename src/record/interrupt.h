// Ctrl-C during a recording: SIGINT and SIGTERM only raise a flag while a StopSignals is alive,
// and the recording loop checks it after each frame, so that it can remove its temporary file
// and exit with one line instead of dying with a half-written video.
#pragma once

namespace gd {

class StopSignals {
 public:
  StopSignals();   // installs the handlers
  ~StopSignals();  // puts the previous ones back
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // The signal that arrived (SIGINT or SIGTERM), or 0.
  int caught() const;
};

}  // namespace gd
