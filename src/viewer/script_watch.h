// Notices when the --script file is saved again, so that the viewer can reload it while a
// lecturer edits a scene. Polls the file's modification time and size (cheap: one stat).
#pragma once

#include <string>

namespace gd {

class ScriptWatch {
 public:
  explicit ScriptWatch(std::string path);
  // Whether the file changed since the last call (or since construction); a file that went
  // missing is no change (the scene goes on as it was loaded).
  bool changed();
  const std::string& path() const { return path_; }
  bool active() const { return !path_.empty(); }

 private:
  std::string path_;
  long long stamp_ = 0;
};

}  // namespace gd
