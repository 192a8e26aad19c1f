// A model file replaced while the viewer runs. The viewer loads the model once at the start; when
// the file changes on disk (viewer/file_watch.h) it loads it again and, if it loads, draws the
// new model from then on; if it does not (a broken or half-copied file), or the file is gone, the
// model on screen stays and a message says why. The orientation and everything else stay.
#pragma once

#include <string>

#include "viewer/file_watch.h"
#include "viewer/frame_target.h"

namespace gd {

class ModelWatch {
 public:
  // Watches `path`, the model `target` draws. `wake` as for FileWatch.
  ModelWatch(std::string path, FrameTarget& target, std::function<void()> wake);

  struct Result {
    std::string message;  // "" when nothing changed
    bool error = false;   // the model on screen is the old one
  };
  // Reloads the model if its file changed since the last call.
  Result poll();

 private:
  std::string path_;
  FrameTarget& target_;
  FileWatch watch_;
};

}  // namespace gd
