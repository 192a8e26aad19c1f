#include "viewer/file_watch.h"

#include <sys/stat.h>

#include <chrono>

namespace gd {

bool FileWatch::Stamp::operator==(const Stamp& o) const {
  if (exists != o.exists) return false;
  if (!exists) return true;
  return dev == o.dev && ino == o.ino && size == o.size && mtime.tv_sec == o.mtime.tv_sec &&
         mtime.tv_nsec == o.mtime.tv_nsec;
}

FileWatch::Stamp FileWatch::stamp_of(const std::string& path) {
  Stamp s;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return s;
  s.exists = true;
  s.dev = st.st_dev;
  s.ino = st.st_ino;
  s.size = st.st_size;
  s.mtime = st.st_mtim;
  return s;
}

FileWatch::FileWatch(std::string path, std::function<void()> wake, double poll_seconds)
    : path_(std::move(path)),
      wake_(std::move(wake)),
      poll_seconds_(poll_seconds),
      reported_(stamp_of(path_)),
      thread_([this] { run(); }) {}

FileWatch::~FileWatch() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  stop_cv_.notify_all();
  thread_.join();
}

FileWatch::Change FileWatch::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  const Change c = pending_;
  pending_ = Change::None;
  return c;
}

void FileWatch::run() {
  const auto period = std::chrono::duration<double>(poll_seconds_);
  Stamp last_seen = reported_;
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_cv_.wait_for(lock, period, [this] { return stop_; })) {
    lock.unlock();
    const Stamp now = stamp_of(path_);
    lock.lock();
    // Reported once it has held still for one look, and only if it differs from the last report.
    const bool settled = now == last_seen;
    last_seen = now;
    if (!settled || now == reported_) continue;
    reported_ = now;
    pending_ = now.exists ? Change::Changed : Change::Gone;
    lock.unlock();
    if (wake_) wake_();
    lock.lock();
  }
}

}  // namespace gd
