// The bad-input table runner. cases.txt holds the table; this program both runs
// its rows against the real gimbal-demo binary and prints it as markdown (TABLE.md):
//
//   badinput --demo BIN --inputs DIR --work DIR --row NAME cases.txt   run one row (CTest)
//   badinput --demo BIN --inputs DIR --work DIR cases.txt              run every row
//   badinput --markdown cases.txt                                      print TABLE.md
//   badinput --check-markdown TABLE.md cases.txt                       TABLE.md is up to date?
//
// For each row it makes the input file in WORK/NAME/in/, runs gimbal-demo there with its working
// folder WORK/NAME/out/ (empty) and checks: the exit status; stderr is exactly one line and it
// contains the expected text (with @IN etc. replaced); stdout is empty; no signal (a crash, or a
// sanitizer abort); nothing at all left in out/ (no PNG, no temporary file). A row that expects
// success must leave exactly the PNG it was asked for. Exit 0 pass, 1 fail, 77 skipped (the row
// needs a GL context and none can be made here, or a video encoder and the build has none).
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

constexpr int kSkip = 77;
constexpr int kRowTimeoutSeconds = 120;  // a row that renders runs a few seconds, under ASan too

struct Row {
  int line = 0;
  std::string name, what, input, args, message;
  int exit = 0;
};

[[noreturn]] void table_error(const Row& r, const std::string& what) {
  throw std::runtime_error("cases.txt:" + std::to_string(r.line) + ": " + r.name + ": " + what);
}

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return {};
  const size_t b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  size_t at = 0;
  for (;;) {
    const size_t bar = line.find(" | ", at);
    out.push_back(trim(line.substr(at, bar == std::string::npos ? std::string::npos : bar - at)));
    if (bar == std::string::npos) return out;
    at = bar + 3;
  }
}

std::vector<Row> read_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<Row> rows;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (trim(line).empty() || line[0] == '#') continue;
    const std::vector<std::string> f = split_fields(line);
    Row r;
    r.line = number;
    r.name = f[0];
    if (f.size() != 6)
      table_error(r, "expected 6 fields separated by ' | ', got " + std::to_string(f.size()));
    r.what = f[1];
    r.input = f[2];
    r.args = f[3];
    r.exit = std::stoi(f[4]);
    r.message = f[5] == "-" ? "" : f[5];
    for (const Row& o : rows) {
      if (o.name == r.name) table_error(r, "name used twice");
    }
    if (r.exit != 0 && r.message.empty())
      table_error(r, "a failing row needs its expected message");
    // Exit 1 is a file, model, script or output problem: the message must name that file.
    if (r.exit == 1 && r.message.find('@') == std::string::npos && r.message[0] != '/')
      table_error(r, "an exit-1 row's message must name the file (@IN, @OUT, ... or a path)");
    rows.push_back(r);
  }
  return rows;
}

// --- Inputs ------------------------------------------------------------------------------------

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error(p.string() + ": cannot read");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_file(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error(p.string() + ": cannot write");
}

// \n \r \t \0 \\ and \xNN, for text inputs.
std::string unescape(const Row& r, const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '\\' || i + 1 == s.size()) {
      out += s[i];
      continue;
    }
    const char c = s[++i];
    if (c == 'n') out += '\n';
    else if (c == 'r') out += '\r';
    else if (c == 't') out += '\t';
    else if (c == '0') out += '\0';
    else if (c == '\\') out += '\\';
    else if (c == 'x' && i + 2 < s.size()) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else table_error(r, std::string("unknown escape \\") + c);
  }
  return out;
}

struct Places {
  std::string in, out, outdir, blocked, work, full;
};

std::string expand(std::string s, const Places& p) {
  const std::pair<const char*, const std::string*> names[] = {
      {"@OUTDIR", &p.outdir},   {"@OUT", &p.out},   {"@IN", &p.in},
      {"@BLOCKED", &p.blocked}, {"@WORK", &p.work}, {"@FULL", &p.full}};
  for (const auto& [key, value] : names) {
    for (size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + value->size()))
      s.replace(at, std::strlen(key), *value);
  }
  return s;
}

// Makes the row's input at p.in from its spec ('-' and 'missing': nothing is made).
void make_input(const Row& r, const fs::path& inputs, const Places& p) {
  if (r.input == "-") return;
  const size_t eq = r.input.find(" = ");
  if (eq == std::string::npos) table_error(r, "input must be '-' or 'NAME = SPEC'");
  const std::string spec = r.input.substr(eq + 3);
  std::istringstream words(spec);
  std::string kind;
  words >> kind;
  if (kind == "missing") return;
  if (kind == "folder") {
    fs::create_directories(p.in);
    return;
  }
  if (kind == "text:") {
    const size_t colon = spec.find(':');
    std::string text = spec.substr(colon + 1);
    if (!text.empty() && text[0] == ' ') text.erase(0, 1);
    write_file(p.in, expand(unescape(r, text), p));
    return;
  }
  std::string base_name;
  words >> base_name;
  if (!base_name.empty() && base_name.back() == ':') base_name.pop_back();
  std::string bytes = read_file(inputs / base_name);
  if (kind == "copy") {
  } else if (kind == "cut") {
    size_t n = 0;
    words >> n;
    if (!words || n >= bytes.size()) table_error(r, "cut needs a length below the file's size");
    bytes.resize(n);
  } else if (kind == "poke") {
    size_t offset = 0;
    std::string hex;
    words >> offset >> hex;
    if (!words || hex.size() % 2 || offset + hex.size() / 2 > bytes.size())
      table_error(r, "poke needs OFFSET HEXBYTES inside the file");
    for (size_t i = 0; i < hex.size(); i += 2)
      bytes[offset + i / 2] = static_cast<char>(std::stoi(hex.substr(i, 2), nullptr, 16));
  } else if (kind == "edit") {
    // edit FILE: OLD => NEW, OLD occurring exactly once (so the edit cannot silently miss).
    const size_t colon = spec.find(": "), arrow = spec.find(" => ");
    if (colon == std::string::npos || arrow == std::string::npos || arrow < colon)
      table_error(r, "edit needs 'FILE: OLD => NEW'");
    const std::string from = spec.substr(colon + 2, arrow - colon - 2), to = spec.substr(arrow + 4);
    const size_t at = bytes.find(from);
    if (at == std::string::npos || bytes.find(from, at + 1) != std::string::npos)
      table_error(r, "edit: '" + from + "' must occur exactly once in " + base_name);
    bytes.replace(at, from.size(), to);
  } else {
    table_error(r, "unknown input kind '" + kind + "'");
  }
  write_file(p.in, bytes);
}

// Arguments split at spaces; '' quotes (an empty argument is '').
std::vector<std::string> split_args(const Row& r, const std::string& s) {
  std::vector<std::string> out;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && s[i] == ' ') ++i;
    if (i == s.size()) break;
    std::string a;
    if (s[i] == '\'') {
      const size_t end = s.find('\'', i + 1);
      if (end == std::string::npos) table_error(r, "unterminated ' in the arguments");
      a = s.substr(i + 1, end - i - 1);
      i = end + 1;
    } else {
      while (i < s.size() && s[i] != ' ') a += s[i++];
    }
    out.push_back(a);
  }
  return out;
}

// --- @FULL: a full file system ----------------------------------------------------------------

// A 64 KiB tmpfs mounted at `dir` and filled to its last block by the file `filler`, so that any
// write there fails with ENOSPC (creating a file still works: tmpfs counts inodes apart).
// Mounting needs root (CAP_SYS_ADMIN); where it is refused the row is skipped with the reason.
class FullDisk {
 public:
  static constexpr const char* kFiller = "filler";
  explicit FullDisk(const fs::path& dir) : dir_(dir) {
    fs::create_directories(dir_);
    if (mount("tmpfs", dir_.c_str(), "tmpfs", MS_NOSUID | MS_NODEV | MS_NOEXEC, "size=64k") != 0) {
      why_ = "cannot mount a 64 KiB tmpfs at " + dir_.string() + " (" + std::strerror(errno) +
             "): a full file system needs root";
      return;
    }
    mounted_ = true;
    const int fd = open((dir_ / kFiller).c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const std::string block(4096, 'x');
    ssize_t n = 0;
    while (fd >= 0 && (n = write(fd, block.data(), block.size())) > 0) {
    }
    const int err = errno;
    if (fd >= 0) close(fd);
    if (fd < 0 || n >= 0 || err != ENOSPC)
      throw std::runtime_error(dir_.string() + ": could not fill the tmpfs (" + std::strerror(err) +
                               ")");
  }
  ~FullDisk() {
    if (mounted_) umount2(dir_.c_str(), MNT_DETACH);
  }
  FullDisk(const FullDisk&) = delete;
  FullDisk& operator=(const FullDisk&) = delete;
  const std::string& why_not() const { return why_; }

 private:
  fs::path dir_;
  bool mounted_ = false;
  std::string why_;
};

// --- Running the binary ------------------------------------------------------------------------

struct Result {
  int status = -1;  // exit status, or -1 with signal set
  int signal = 0;
  bool timed_out = false;
  std::string out, err;
};

Result run(const std::string& demo, const std::vector<std::string>& args, const std::string& cwd) {
  int out_pipe[2], err_pipe[2];
  if (pipe(out_pipe) != 0 || pipe(err_pipe) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    dup2(out_pipe[1], 1);
    dup2(err_pipe[1], 2);
    close(out_pipe[0]);
    close(err_pipe[0]);
    const int null_in = open("/dev/null", O_RDONLY);
    dup2(null_in, 0);
    if (chdir(cwd.c_str()) != 0) _exit(126);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(demo.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(demo.c_str(), argv.data());
    _exit(127);
  }
  close(out_pipe[1]);
  close(err_pipe[1]);
  Result res;
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&res.out, &res.err};
  int open_fds = 2;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(kRowTimeoutSeconds);
  while (open_fds > 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0) {
      kill(pid, SIGKILL);
      res.timed_out = true;
      break;
    }
    if (poll(fds, 2, static_cast<int>(left)) < 0 && errno != EINTR) break;
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char buf[4096];
      const ssize_t n = read(fds[k].fd, buf, sizeof buf);
      if (n > 0) {
        sinks[k]->append(buf, static_cast<size_t>(n));
      } else {
        close(fds[k].fd);
        fds[k].fd = -1;
        --open_fds;
      }
    }
  }
  for (const pollfd& f : fds) {
    if (f.fd >= 0) close(f.fd);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status)) res.status = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) res.signal = WTERMSIG(status);
  return res;
}

std::vector<std::string> files_below(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    out.push_back(fs::relative(it->path(), dir).string());
  }
  return out;
}

std::string show(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (c == '\n') out += "\\n";
    else if (c < 0x20 || c == 0x7f) {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", c);
      out += b;
    } else out += static_cast<char>(c);
  }
  return out;
}

// What gimbal-demo says to --record OUT.mp4 when it was built without FFmpeg's libraries.
constexpr const char* kNoVideoEncoder = "this build has no video encoder";

bool is_context_failure(const std::string& err) {
  for (const char* p : {"gimbal-demo: egl: ", "gimbal-demo: osmesa: ", "gimbal-demo: auto: "}) {
    if (err.rfind(p, 0) == 0) return true;
  }
  return false;
}

// Runs one row; prints what it found. Returns 0, 1 or kSkip.
int run_row(const Row& r, const std::string& demo, const fs::path& inputs, const fs::path& work) {
  const fs::path dir = fs::absolute(work) / r.name;
  fs::remove_all(dir);
  fs::create_directories(dir / "in");
  fs::create_directories(dir / "out");
  Places p;
  p.work = dir.string();
  p.outdir = (dir / "out").string();
  p.out = (dir / "out" / "out.png").string();
  p.blocked = (dir / "blocked").string();  // a regular file: nothing can be created below it
  write_file(p.blocked, "a file, not a folder\n");
  // A file beside in/, so that a '..' URI fails because of the policy, not because it is missing.
  write_file(dir / "indices.bin", std::string("\0\0\1\0\2\0\0\0", 8));
  std::string in_name = r.input == "-" ? "unused" : r.input.substr(0, r.input.find(" = "));
  p.in = (dir / "in" / in_name).string();
  p.full = (dir / "full").string();
  std::unique_ptr<FullDisk> full;
  if ((r.input + r.args + r.message).find("@FULL") != std::string::npos) {
    full = std::make_unique<FullDisk>(p.full);
    if (!full->why_not().empty()) {
      std::printf("SKIPPED: %s: %s\n", r.name.c_str(), full->why_not().c_str());
      return kSkip;
    }
  }
  make_input(r, inputs, p);

  std::vector<std::string> args = split_args(r, r.args);
  for (std::string& a : args) a = expand(a, p);
  const std::string expected = expand(r.message, p);
  const Result res = run(demo, args, p.outdir);

  std::vector<std::string> problems;
  const auto problem = [&](const std::string& s) { problems.push_back(s); };
  if (res.timed_out) problem("timed out after " + std::to_string(kRowTimeoutSeconds) + " s");
  if (res.signal)
    problem("killed by signal " + std::to_string(res.signal) + " (" + strsignal(res.signal) + ")");
  if (!res.signal && res.status != r.exit)
    problem("exit status " + std::to_string(res.status) + ", expected " + std::to_string(r.exit));
  const std::vector<std::string> left = files_below(p.outdir);
  if (r.exit == 0) {
    if (!res.err.empty()) problem("stderr not empty");
    if (left.size() != 1 || left[0] != "out.png") problem("out/ must hold exactly out.png");
  } else {
    const size_t nl = res.err.find('\n');
    if (res.err.empty()) problem("nothing on stderr");
    else if (nl != res.err.size() - 1) problem("stderr is not exactly one line");
    else if (res.err.find(expected) == std::string::npos)
      problem("stderr does not contain '" + show(expected) + "'");
    else if (res.err.rfind("gimbal-demo: ", 0) != 0)
      problem("stderr does not start with 'gimbal-demo: '");
    for (const std::string& f : left) problem("left behind in out/: " + f);
  }
  if (!res.out.empty()) problem("stdout not empty: '" + show(res.out.substr(0, 200)) + "'");
  if (read_file(p.blocked) != "a file, not a folder\n") problem("the blocking file was changed");
  if (full) {
    for (const std::string& f : files_below(p.full))
      if (f != FullDisk::kFiller) problem("left behind on the full file system: " + f);
    full.reset();
  }

  std::printf("row %s (cases.txt:%d)\n  command: gimbal-demo", r.name.c_str(), r.line);
  for (const std::string& a : args) std::printf(" %s", a.empty() ? "''" : a.c_str());
  std::printf("\n  exit %d%s, stderr: %s\n", res.status,
              res.signal ? (" signal " + std::to_string(res.signal)).c_str() : "",
              show(res.err.substr(0, 2000)).c_str());
  if (!problems.empty() && is_context_failure(res.err) &&
      expected.find("egl") == std::string::npos) {
    std::printf("SKIPPED: %s needs a GL context, and none can be made here\n", r.name.c_str());
    return kSkip;
  }
  if (!problems.empty() && res.err.find(kNoVideoEncoder) != std::string::npos &&
      expected.find(kNoVideoEncoder) == std::string::npos) {
    std::printf("SKIPPED: %s needs a video encoder, and this build has none (no FFmpeg)\n",
                r.name.c_str());
    return kSkip;
  }
  if (problems.empty()) {
    std::printf("PASS %s\n", r.name.c_str());
    full.reset();
    fs::remove_all(dir);
    return 0;
  }
  for (const std::string& s : problems) std::printf("  FAIL: %s\n", s.c_str());
  std::printf("FAIL %s (files kept in %s)\n", r.name.c_str(), dir.c_str());
  return 1;
}

// --- Markdown ----------------------------------------------------------------------------------

std::string cell(const std::string& s) {
  if (s.empty() || s == "-") return s.empty() ? "" : "-";
  std::string esc;
  for (char c : s) {
    if (c == '|') esc += "\\|";
    else esc += c;
  }
  return "`" + esc + "`";
}

std::string markdown(const std::vector<Row>& rows) {
  std::string md =
      "<!-- Generated from tests/badinput/cases.txt by tests/badinput/badinput --markdown; do not\n"
      "     edit. Regenerate: cmake --build BUILD --target update-badinput-table -->\n"
      "# Bad inputs\n\n"
      "Each row runs the real `gimbal-demo` binary (CTest `badinput.NAME`). Every failing row "
      "must\n"
      "exit with the status shown (1: a file, model, script or output problem; 2: a bad command\n"
      "line), print exactly one line on stderr, `gimbal-demo: ` and then text containing the\n"
      "expected message, print nothing on stdout, not crash (the suite also runs under ASan and\n"
      "UBSan) and leave no file behind: neither the PNG nor a temporary file.\n\n"
      "Placeholders: `@IN` is the row's input file (made as the input column says: `edit` "
      "replaces\n"
      "text that occurs exactly once, `cut` keeps the first N bytes, `poke` overwrites bytes at "
      "an\n"
      "offset, `text:` is the whole file with C escapes; the base files are in\n"
      "`tests/badinput/inputs/`), `@OUT` is `out.png` in an empty folder `@OUTDIR` (also the "
      "working\n"
      "folder), `@BLOCKED` is a regular file (so nothing can be created below it, even by root),\n"
      "`@FULL` a folder on a 64 KiB tmpfs filled to its last block (rows with it need root to\n"
      "mount it and are skipped, with the reason, elsewhere).\n"
      "A file `indices.bin` sits one folder above `@IN`, so a `..` URI is refused, not missing.\n\n"
      "| # | case | what is wrong | input | arguments | exit | stderr contains |\n"
      "|---|------|---------------|-------|-----------|------|-----------------|\n";
  int n = 0;
  for (const Row& r : rows) {
    md += "| " + std::to_string(++n) + " | " + r.name + " | " + r.what + " | " + cell(r.input) +
          " | " + cell(r.args) + " | " + std::to_string(r.exit) + " | " +
          (r.exit == 0 ? std::string("(nothing; writes `@OUT`)") : cell(r.message)) + " |\n";
  }
  return md;
}

int usage() {
  std::fprintf(stderr,
               "usage: badinput --demo BIN --inputs DIR --work DIR [--row NAME] cases.txt\n"
               "       badinput --markdown cases.txt\n"
               "       badinput --check-markdown TABLE.md cases.txt\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string demo, inputs, work, row, table, check_md;
  bool md = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--demo") demo = next();
    else if (a == "--inputs") inputs = next();
    else if (a == "--work") work = next();
    else if (a == "--row") row = next();
    else if (a == "--markdown") md = true;
    else if (a == "--check-markdown") check_md = next();
    else if (table.empty() && a[0] != '-') table = a;
    else return usage();
  }
  if (table.empty()) return usage();
  try {
    const std::vector<Row> rows = read_table(table);
    if (md) {
      std::fputs(markdown(rows).c_str(), stdout);
      return 0;
    }
    if (!check_md.empty()) {
      if (read_file(check_md) == markdown(rows)) {
        std::printf("%s is up to date with %s (%zu rows)\n", check_md.c_str(), table.c_str(),
                    rows.size());
        return 0;
      }
      std::printf(
          "%s is out of date: regenerate it with\n  cmake --build BUILD --target "
          "update-badinput-table\n",
          check_md.c_str());
      return 1;
    }
    if (demo.empty() || inputs.empty() || work.empty()) return usage();
    int failed = 0, skipped = 0, found = 0;
    for (const Row& r : rows) {
      if (!row.empty() && r.name != row) continue;
      ++found;
      const int rc = run_row(r, demo, inputs, work);
      failed += rc == 1;
      skipped += rc == kSkip;
    }
    if (found == 0) {
      std::fprintf(stderr, "badinput: no row '%s' in %s\n", row.c_str(), table.c_str());
      return 1;
    }
    if (failed) return 1;
    return skipped == found ? kSkip : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "badinput: %s\n", e.what());
    return 1;
  }
}
