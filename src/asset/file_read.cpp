// A careful whole-file reader. std::ifstream would happily "open" a directory and report zero
// bytes, or block forever on a FIFO, so we use open(2) with O_NONBLOCK (never blocks on a FIFO or
// device) and then fstat the descriptor we actually got (no race between checking and opening).
#include "asset/file_read.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

namespace gd::asset {

namespace {

std::string errno_text(int err) { return std::error_code(err, std::generic_category()).message(); }

// Closes the descriptor on every path out of read_regular_file.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

bool read_regular_file(const std::string& path, std::size_t max_bytes,
                       std::vector<unsigned char>& out, std::string& why) {
  out.clear();
  if (path.empty()) {
    why = "empty file name";
    return false;
  }
  if (path.find('\0') != std::string::npos) {
    why = "file name contains a NUL byte";
    return false;
  }
  Fd f;
  f.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (f.fd < 0) {
    why = "cannot open: " + errno_text(errno);
    return false;
  }
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) {
    why = "cannot stat: " + errno_text(errno);
    return false;
  }
  if (S_ISDIR(st.st_mode)) {
    why = "is a directory, not a file";
    return false;
  }
  if (!S_ISREG(st.st_mode)) {
    why = "is not a regular file";
    return false;
  }
  if (st.st_size < 0 || static_cast<unsigned long long>(st.st_size) > max_bytes) {
    why = "is too large (" + std::to_string(static_cast<long long>(st.st_size)) +
          " bytes; the limit is " + std::to_string(max_bytes) + ")";
    return false;
  }
  out.resize(static_cast<std::size_t>(st.st_size));
  std::size_t got = 0;
  // Read until EOF. The file may shrink or grow while we read: we stop at the size fstat gave and
  // trust only the bytes read() actually returned.
  while (got < out.size()) {
    const ssize_t n = ::read(f.fd, out.data() + got, out.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      why = "read error: " + errno_text(errno);
      out.clear();
      return false;
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  out.resize(got);
  return true;
}

}  // namespace gd::asset
