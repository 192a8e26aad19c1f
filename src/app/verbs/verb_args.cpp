#include "app/verbs/verb_args.h"

#include "text/font_face.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace gd {

namespace {
bool is_space(char ch) { return ch == ' ' || ch == '\t' || ch == '\r'; }
}  // namespace

std::vector<std::string_view> split_words(std::string_view s) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_space(s[i])) ++i;
    size_t j = i;
    while (j < s.size() && !is_space(s[j])) ++j;
    if (j > i) words.push_back(s.substr(i, j - i));
    i = j;
  }
  return words;
}

std::string quoted(std::string_view w) {
  static const char hex[] = "0123456789abcdef";
  std::string s = "'";
  for (const char ch : w) {
    const auto u = static_cast<unsigned char>(ch);
    if (u < 0x20 || u == 0x7f) {
      s += "\\x";
      s += hex[u >> 4];
      s += hex[u & 15];
    } else {
      s += ch;
    }
  }
  return s + "'";
}

std::optional<double> parse_number(std::string_view w, double limit) {
  if (w.empty()) return std::nullopt;
  // strtod also reads hex floats and "inf"/"nan"; a script only needs plain decimals.
  for (char ch : w) {
    if (!(std::isdigit(static_cast<unsigned char>(ch)) || ch == '-' || ch == '+' || ch == '.' ||
          ch == 'e' || ch == 'E'))
      return std::nullopt;
  }
  const std::string s(w);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v) || std::fabs(v) > limit)
    return std::nullopt;
  return v;
}

std::optional<std::uint64_t> parse_count(std::string_view w) {
  if (w.empty() || w.size() > 12) return std::nullopt;
  std::uint64_t n = 0;
  for (char ch : w) {
    if (!std::isdigit(static_cast<unsigned char>(ch))) return std::nullopt;
    n = n * 10 + static_cast<std::uint64_t>(ch - '0');
  }
  return n;
}

std::string expect_args(const char* name, size_t want, const Verb::Words& args,
                        std::string_view usage) {
  if (args.size() == want) return {};
  return "'" + std::string(name) + "' takes " + std::to_string(want) + " argument" +
         (want == 1 ? "" : "s") + " (" + std::string(usage) + "), got " +
         std::to_string(args.size());
}

std::string expect_args(const Verb& v, size_t want, const Verb::Words& args) {
  const std::string usage = std::string(v.name) + (*v.usage ? " " : "") + v.usage;
  return expect_args(v.name, want, args, usage);
}

namespace {
constexpr const char* kBadAngle = "bad angle ";
constexpr const char* kDegrees = "degrees, a number up to 1e6";

// "90" or "90°": the lecture writes angles with a degree sign.
std::string_view without_degree_sign(std::string_view w) {
  constexpr std::string_view kSign = "\xc2\xb0";
  if (w.size() > kSign.size() && w.substr(w.size() - kSign.size()) == kSign)
    w.remove_suffix(kSign.size());
  return w;
}

}  // namespace

std::string parse_degrees(std::string_view w, double& out) {
  const auto d = parse_number(without_degree_sign(w), kMaxDegrees);
  if (!d) return kBadAngle + quoted(w) + ": expected " + kDegrees;
  out = *d;
  return {};
}

std::string parse_seconds(std::string_view w, const char* what, double& out) {
  const auto d = parse_number(w, kMaxSeconds);
  if (!d || *d <= 0.0)
    return "bad duration " + quoted(w) + " for '" + what +
           "': expected seconds, more than 0 and up to 600";
  out = *d;
  return {};
}

std::string parse_axis_word(std::string_view w, Axis& out) {
  if (w.size() != 1 || !parse_axis(w[0]) || std::isupper(static_cast<unsigned char>(w[0])))
    return "bad axis " + quoted(w) + ": expected x, y or z";
  out = *parse_axis(w[0]);
  return {};
}

std::string parse_vec3(const Verb::Words& args, size_t first, double limit, const char* bad,
                       const char* expected, glm::dvec3& out) {
  for (int k = 0; k < 3; ++k) {
    const std::string_view w = args[first + static_cast<size_t>(k)];
    const auto d = parse_number(w, limit);
    if (!d) return bad + quoted(w) + ": expected " + expected;
    out[k] = *d;
  }
  return {};
}

std::string parse_angles(const Verb::Words& args, size_t first, glm::dvec3& out) {
  for (int k = 0; k < 3; ++k)
    if (std::string e = parse_degrees(args[first + static_cast<size_t>(k)], out[k]); !e.empty())
      return e;
  return {};
}

std::string parse_switch(std::string_view w, const char* one_shot, std::string_view choices,
                         Switch& out) {
  if (w == "on") out = Switch::On;
  else if (w == "off") out = Switch::Off;
  else if (w == "toggle") out = Switch::Toggle;
  else if (one_shot && w == one_shot) out = Switch::Now;
  else return "bad switch " + quoted(w) + ": expected " + std::string(choices);
  return {};
}

std::string_view rest_from(std::string_view text, std::string_view word) {
  return text.substr(static_cast<size_t>(word.data() - text.data()));
}

std::string trimmed(std::string_view rest) {
  while (!rest.empty() && is_space(rest.front())) rest.remove_prefix(1);
  while (!rest.empty() && is_space(rest.back())) rest.remove_suffix(1);
  return std::string(rest);
}

std::string drawable_text(const std::string& text, const char* what) {
  const std::shared_ptr<const FontFace> font = hud_font();
  const std::vector<std::uint32_t> cps = decode_utf8(text);
  for (size_t i = 0, at = 0; i < cps.size(); ++i) {
    const std::uint32_t cp = cps[i];
    char code[16];
    std::snprintf(code, sizeof code, "U+%04X", cp);
    if (cp == 0xFFFD && text.compare(at, 3, "\xef\xbf\xbd") != 0)
      return std::string(what) + ": not UTF-8 text (a byte that starts no character)";
    // The character itself, as the line had it (control characters shown as \xNN).
    const size_t len = cp < 0x80 ? 1 : cp < 0x800 ? 2 : cp < 0x10000 ? 3 : 4;
    if (!font->can_draw(cp))
      return std::string(what) + ": " + code + " " + quoted(text.substr(at, len)) +
             " is not in the HUD font";
    at += len;
  }
  return {};
}

}  // namespace gd
