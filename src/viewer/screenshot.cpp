#include "viewer/screenshot.h"

#include <fcntl.h>
#include <stdio.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "platform/png_writer.h"

namespace gd {

namespace {

constexpr int kMaxNumber = 9999;

// Moves `from` to `to` unless `to` exists: 0, or the errno (EEXIST when it exists).
int rename_no_replace(const std::string& from, const std::string& to) {
#ifdef RENAME_NOREPLACE
  if (renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return 0;
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) return errno;
#endif
  // Filesystems without RENAME_NOREPLACE: a hard link also fails with EEXIST.
  if (link(from.c_str(), to.c_str()) != 0) return errno;
  unlink(from.c_str());
  return 0;
}

std::string numbered(const std::string& dir, const std::string& prefix, int n) {
  char num[16];
  std::snprintf(num, sizeof num, "%04d", n);
  return (dir.empty() || dir == "." ? std::string() : dir + "/") + prefix + "-" + num + ".png";
}

}  // namespace

std::string save_numbered_png(const std::string& dir, const std::string& prefix, int width,
                              int height, const std::vector<std::uint8_t>& rgba_bottom_up,
                              int& hint) {
  const std::string tmp = (dir.empty() ? std::string(".") : dir) + "/." + prefix + "-writing-" +
                          std::to_string(getpid()) + ".png";
  const int start = hint >= 1 && hint <= kMaxNumber ? hint : 1;
  try {
    write_png(tmp, width, height, rgba_bottom_up);
  } catch (const OutputError& e) {
    // The message names the file the user asked for, not our private name (write_png has
    // removed that already): "gimbal-demo-0003.png: cannot write (No space left on device)".
    std::string m = e.what();
    if (m.rfind(tmp, 0) == 0) m.replace(0, tmp.size(), numbered(dir, prefix, start));
    throw OutputError(m);
  }
  for (int i = 0; i < kMaxNumber; ++i) {
    const int n = (start - 1 + i) % kMaxNumber + 1;
    const std::string path = numbered(dir, prefix, n);
    const int err = rename_no_replace(tmp, path);
    if (err == 0) {
      hint = n + 1;
      return path;
    }
    if (err != EEXIST) {
      unlink(tmp.c_str());
      throw OutputError(path + ": cannot write (" + std::strerror(err) + ")");
    }
  }
  unlink(tmp.c_str());
  throw OutputError(numbered(dir, prefix, kMaxNumber) + ": cannot write (all " +
                    std::to_string(kMaxNumber) + " numbered names are taken)");
}

}  // namespace gd
