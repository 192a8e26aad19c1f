#include "viewer/script_watch.h"

#include <sys/stat.h>

namespace gd {

namespace {

long long stamp_of(const std::string& path) {
  struct stat st {};
  if (path.empty() || stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return 0;
  return static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec +
         static_cast<long long>(st.st_size) * 7919;  // a rewrite within the same tick shows too
}

}  // namespace

ScriptWatch::ScriptWatch(std::string path) : path_(std::move(path)), stamp_(stamp_of(path_)) {}

bool ScriptWatch::changed() {
  const long long now = stamp_of(path_);
  if (now == 0 || now == stamp_) return false;
  stamp_ = now;
  return true;
}

}  // namespace gd
