// Message helpers: every message must stay one line whatever bytes the file put into it.
#include "asset/problem.h"

#include <cstddef>
#include <cstdio>

namespace gd::asset {

namespace {
// Long enough for any of our messages with a path in it; short enough that a hostile 100 MB string
// in a file cannot flood a terminal.
constexpr std::size_t kMaxMessageBytes = 600;

bool is_control(unsigned char c) { return c < 0x20 || c == 0x7f; }
}  // namespace

void fail(const std::string& message) { throw Problem(message); }

std::string one_line(const std::string& text) {
  std::string out;
  out.reserve(text.size() < kMaxMessageBytes ? text.size() : kMaxMessageBytes);
  bool pending_space = false;
  for (char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (is_control(c) || c == ' ') {
      pending_space = !out.empty();
      continue;
    }
    if (out.size() >= kMaxMessageBytes) {
      out += "...";
      break;
    }
    if (pending_space) out += ' ';
    pending_space = false;
    out += ch;
  }
  return out;
}

std::string first_line(const std::string& text) {
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = one_line(text.substr(start, end - start));
    if (!line.empty()) return line;
    start = end + 1;
  }
  return std::string();
}

std::string quoted(const std::string& text) {
  constexpr std::size_t kMaxQuoted = 80;
  std::string out = "'";
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (i == kMaxQuoted) {
      out += "...";
      break;
    }
    const auto c = static_cast<unsigned char>(text[i]);
    if (is_control(c)) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += text[i];
    }
  }
  out += "'";
  return out;
}

}  // namespace gd::asset
