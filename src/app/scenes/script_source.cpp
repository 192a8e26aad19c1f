// open(2) and read(2) rather than std::ifstream, which cannot size a pipe (tellg gives -1). A FIFO
// blocks in open until its writer comes, as `cat FIFO` does: that is what a FIFO is for.
#include "app/scenes/script_source.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "app/scenes/script.h"

namespace gd {

namespace {

constexpr size_t kChunk = 64 * 1024;

struct Fd {
  int fd = -1;
  bool owned = true;
  ~Fd() {
    if (fd >= 0 && owned) ::close(fd);
  }
};

[[noreturn]] void fail(const std::string& name, const std::string& what) {
  throw ScriptError(name + ": " + what);
}

std::string too_large() {
  return "script file is larger than " + std::to_string(kMaxScriptBytes >> 20) + " MiB";
}

void open_source(const std::string& path, const std::string& name, Fd& f) {
  if (path == "-") {
    f.fd = 0;
    f.owned = false;
    return;
  }
  do {
    f.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY);
  } while (f.fd < 0 && errno == EINTR);
  if (f.fd < 0) fail(name, std::string("cannot open script file (") + std::strerror(errno) + ")");
}

}  // namespace

ScriptSource read_script_source(const std::string& path) {
  ScriptSource src;
  src.name = path == "-" ? kStdinName : path;
  Fd f;
  open_source(path, src.name, f);
  struct stat st {};
  if (::fstat(f.fd, &st) != 0)
    fail(src.name, std::string("cannot read script file (") + std::strerror(errno) + ")");
  if (S_ISDIR(st.st_mode)) fail(src.name, "cannot read script file: it is a folder");
  if (S_ISREG(st.st_mode) && st.st_size > kMaxScriptBytes) fail(src.name, too_large());
  // Pipes and devices have no size: read up to the cap, and stop at the first NUL byte, which
  // the parser reports with its line (so /dev/zero ends after one chunk).
  char buf[kChunk];
  for (;;) {
    const ssize_t n = ::read(f.fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0)
      fail(src.name, std::string("cannot read script file (") + std::strerror(errno) + ")");
    if (n == 0) break;
    if (static_cast<long long>(src.text.size()) + n > kMaxScriptBytes) fail(src.name, too_large());
    src.text.append(buf, static_cast<size_t>(n));
    if (std::memchr(buf, '\0', static_cast<size_t>(n)) != nullptr) break;
  }
  return src;
}

}  // namespace gd
