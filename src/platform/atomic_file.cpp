#include "platform/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

#include "platform/png_writer.h"

namespace gd {
namespace {

std::atomic<unsigned> temp_counter{0};

[[noreturn]] void cannot_write(const std::string& path, const std::string& reason) {
  throw OutputError(path + ": cannot write (" + reason + ")");
}

// Writes all of `bytes` to `fd`; false with errno set on failure.
bool write_all(int fd, const unsigned char* bytes, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, bytes, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    bytes += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

void write_file_atomic(const std::string& path, const unsigned char* bytes, std::size_t size) {
  // A temporary name in the same folder, so that rename() is atomic.
  const std::string temp =
      path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(temp_counter++);
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) cannot_write(path, std::strerror(errno));
  const bool written = write_all(fd, bytes, size);
  int saved_errno = errno;
  const bool closed = ::close(fd) == 0;
  if (written && !closed) saved_errno = errno;
  if (!written || !closed) {
    ::unlink(temp.c_str());
    cannot_write(path, std::strerror(saved_errno));
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    saved_errno = errno;
    ::unlink(temp.c_str());
    cannot_write(path, std::strerror(saved_errno));
  }
}

void write_file_atomic(const std::string& path, const std::string& text) {
  write_file_atomic(path, reinterpret_cast<const unsigned char*>(text.data()), text.size());
}

}  // namespace gd
