// Watches one file from a thread of its own: twice a second it stats the path, and when what it
// finds (which file, its size, its modification time, or that it is gone) differs from what was
// last reported and has stayed so for one more look, it records the change and calls `wake`
// (the viewer: glfwPostEmptyEvent, so that a window asleep in its event queue looks). A file
// still being written keeps changing and is reported once it is still. No window system here.
#pragma once

#include <sys/types.h>

#include <condition_variable>
#include <ctime>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace gd {

class FileWatch {
 public:
  enum class Change { None, Changed, Gone };

  // Takes the file as it is now as the known state. `wake` runs on the watching thread.
  FileWatch(std::string path, std::function<void()> wake, double poll_seconds = 0.5);
  ~FileWatch();  // stops and joins the thread
  FileWatch(const FileWatch&) = delete;
  FileWatch& operator=(const FileWatch&) = delete;

  // The change since the last call (None if none); from the thread that owns the watch.
  Change take();

  struct Stamp {
    bool exists = false;
    dev_t dev = 0;
    ino_t ino = 0;
    off_t size = 0;
    timespec mtime{};
    bool operator==(const Stamp& o) const;
  };
  static Stamp stamp_of(const std::string& path);

 private:
  void run();

  const std::string path_;
  const std::function<void()> wake_;
  const double poll_seconds_;
  std::mutex mutex_;
  std::condition_variable stop_cv_;
  bool stop_ = false;
  Change pending_ = Change::None;
  Stamp reported_;  // the state last reported (at first: when the watch began)
  std::thread thread_;
};

}  // namespace gd
