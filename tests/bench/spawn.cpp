// Times whole processes: wall time (fork to reaped, steady clock) and peak resident memory
// (ru_maxrss of that one child, from wait4: the child's own figure, not the maximum over every
// child this process ever had, as getrusage(RUSAGE_CHILDREN) would give).
//
//   bench_spawn [--reps N] [--warmup N] 'NAME=[VAR=VALUE ...] PROGRAM ARG ...' ...
//
// Each command is one argument, split on spaces (no quoting: the benchmark's paths have none);
// leading VAR=VALUE words go into the child's environment. Commands are run round-robin, `reps`
// rounds after `warmup` uncounted rounds (page cache, first JIT cache fills), so a slow patch on
// the machine hits them all alike. The child's stdout and stderr go to a temporary file that is
// shown only when it fails; any non-zero exit stops the benchmark with exit status 1.
//
// Prints, per command, a line for people and one for run_benchmarks.sh:
//   @spawn NAME median_ms min_ms max_ms median_maxrss_kb max_maxrss_kb median_cpu_ms
// (CPU: the child's user + system time, all its threads; it moves less than wall time when other
// work shares the machine.)
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench_util.h"

extern char** environ;

namespace {

struct Command {
  std::string name;
  std::vector<std::string> env;   // VAR=VALUE
  std::vector<std::string> argv;  // program and arguments
  std::vector<double> wall_ms;
  std::vector<double> maxrss_kb;
  std::vector<double> cpu_ms;  // user + system, all the child's threads
};

std::string log_path() {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/bench_spawn-" + std::to_string(::getpid()) +
         ".log";
}

// Runs one command; returns false (after printing its output) when it fails.
bool run_once(Command& c, bool record) {
  const std::string log = log_path();
  std::vector<char*> argv;
  for (std::string& a : c.argv) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<char*> envp;
  for (char** e = environ; *e; ++e) envp.push_back(*e);
  for (std::string& e : c.env) envp.push_back(e.data());  // later entries win in getenv
  envp.push_back(nullptr);

  const double t0 = gd::bench::now_ms();
  const pid_t pid = ::fork();
  if (pid < 0) {
    std::perror("bench_spawn: fork");
    return false;
  }
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
    }
    ::execvpe(argv[0], argv.data(), envp.data());
    std::fprintf(stderr, "bench_spawn: cannot run %s: %s\n", argv[0], std::strerror(errno));
    ::_exit(127);
  }
  int status = 0;
  struct rusage ru {};
  if (::wait4(pid, &status, 0, &ru) != pid) {
    std::perror("bench_spawn: wait4");
    return false;
  }
  const double t1 = gd::bench::now_ms();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "bench_spawn: '%s' failed (%s %d); its output:\n", c.name.c_str(),
                 WIFEXITED(status) ? "exit" : "signal",
                 WIFEXITED(status) ? WEXITSTATUS(status) : WTERMSIG(status));
    if (FILE* f = std::fopen(log.c_str(), "r")) {
      char buf[4096];
      std::size_t n;
      while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) std::fwrite(buf, 1, n, stderr);
      std::fclose(f);
    }
    std::remove(log.c_str());
    return false;
  }
  std::remove(log.c_str());
  if (record) {
    c.wall_ms.push_back(t1 - t0);
    c.maxrss_kb.push_back(static_cast<double>(ru.ru_maxrss));  // kilobytes on Linux
    const auto ms = [](const timeval& tv) { return tv.tv_sec * 1e3 + tv.tv_usec * 1e-3; };
    c.cpu_ms.push_back(ms(ru.ru_utime) + ms(ru.ru_stime));
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 7, warmup = 1;
  std::vector<Command> commands;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--reps" || a == "--warmup") && i + 1 < argc) {
      (a == "--reps" ? reps : warmup) = std::atoi(argv[++i]);
      continue;
    }
    const std::size_t eq = a.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::fprintf(stderr,
                   "usage: bench_spawn [--reps N] [--warmup N] 'NAME=PROGRAM ARG ...' ...\n");
      return 2;
    }
    Command c;
    c.name = a.substr(0, eq);
    for (const std::string& w : gd::bench::split(a.substr(eq + 1), ' ')) {
      if (c.argv.empty() && w.find('=') != std::string::npos) c.env.push_back(w);
      else c.argv.push_back(w);
    }
    if (c.argv.empty()) {
      std::fprintf(stderr, "bench_spawn: '%s' has no program\n", c.name.c_str());
      return 2;
    }
    commands.push_back(std::move(c));
  }
  if (commands.empty() || reps < 1) {
    std::fprintf(stderr, "usage: bench_spawn [--reps N] [--warmup N] 'NAME=PROGRAM ARG ...' ...\n");
    return 2;
  }
  for (int r = 0; r < warmup + reps; ++r)
    for (Command& c : commands)
      if (!run_once(c, r >= warmup)) return 1;

  std::printf("%-16s %10s %10s %10s %14s %14s %12s\n", "process", "median ms", "min ms", "max ms",
              "median RSS MiB", "max RSS MiB", "median CPU ms");
  for (const Command& c : commands) {
    const auto [mn, mx] = std::minmax_element(c.wall_ms.begin(), c.wall_ms.end());
    const double rss_max = *std::max_element(c.maxrss_kb.begin(), c.maxrss_kb.end());
    const double rss_med = gd::bench::median(c.maxrss_kb);
    const double cpu = gd::bench::median(c.cpu_ms);
    std::printf("%-16s %10.1f %10.1f %10.1f %14.1f %14.1f %12.1f\n", c.name.c_str(),
                gd::bench::median(c.wall_ms), *mn, *mx, rss_med / 1024, rss_max / 1024, cpu);
    std::printf("@spawn %s %.2f %.2f %.2f %.0f %.0f %.2f\n", c.name.c_str(),
                gd::bench::median(c.wall_ms), *mn, *mx, rss_med, rss_max, cpu);
  }
  return 0;
}
