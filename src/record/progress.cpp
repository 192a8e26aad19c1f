#include "record/progress.h"

#include <unistd.h>

#include <cstdio>

namespace gd {

namespace {

constexpr auto kRedraw = std::chrono::milliseconds(100);

}  // namespace

Progress::Progress(std::string label, long long total_frames, int fps)
    : label_(std::move(label)), total_(total_frames), fps_(fps), enabled_(::isatty(2) == 1) {}

Progress::~Progress() {
  if (enabled_ && drawn_) std::fputs("\r\033[K", stderr);
}

std::string Progress::line(const std::string& label, long long done, long long total, int fps) {
  char text[160];
  const double pct =
      total > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total) : 0.0;
  std::snprintf(text, sizeof text, "%s: frame %lld/%lld  %.1f/%.1f s  %3.0f%%", label.c_str(), done,
                total, static_cast<double>(done) / fps, static_cast<double>(total) / fps, pct);
  return text;
}

void Progress::update(long long frames_done) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_ < kRedraw) return;
  last_ = now;
  drawn_ = true;
  std::fprintf(stderr, "\r\033[K%s", line(label_, frames_done, total_, fps_).c_str());
  std::fflush(stderr);
}

void Progress::done() {
  if (!enabled_) return;
  std::fprintf(stderr, "\r\033[K%s\n", line(label_, total_, total_, fps_).c_str());
  drawn_ = false;
}

}  // namespace gd
