// The argument grammar every verb parser shares: words, numbers, switches, and the messages for a
// bad one. Each returns "" when the word parsed, else the problem (without file or line).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/verbs/command.h"

namespace gd {

std::vector<std::string_view> split_words(std::string_view s);

// 'word', with control characters shown as \xNN so that a message stays one printable line.
std::string quoted(std::string_view w);

// A finite plain decimal (no hex floats, inf or nan), the whole word, |v| <= limit.
std::optional<double> parse_number(std::string_view w, double limit);
// A whole number of at most 12 digits.
std::optional<std::uint64_t> parse_count(std::string_view w);

// "'NAME' takes N argument(s) (USAGE), got M", or "" when the count is right.
std::string expect_args(const char* name, size_t want, const Verb::Words& args,
                        std::string_view usage);
// The same, reading the verb's own name and usage line.
std::string expect_args(const Verb& v, size_t want, const Verb::Words& args);

std::string parse_degrees(std::string_view w, double& out);
std::string parse_seconds(std::string_view w, const char* what, double& out);
std::string parse_axis_word(std::string_view w, Axis& out);  // x, y or z (lower case)
// Three numbers from args[first..first+2], each |v| <= limit; a bad one gives
// "BAD 'word': expected EXPECTED".
std::string parse_vec3(const Verb::Words& args, size_t first, double limit, const char* bad,
                       const char* expected, glm::dvec3& out);
// Three angles in degrees (up to 1e6 each).
std::string parse_angles(const Verb::Words& args, size_t first, glm::dvec3& out);

// on|off, toggle, and the verb's one-shot word when it has one (`now`, `clear`): the message
// lists `choices`, e.g. "on|off|toggle|clear".
std::string parse_switch(std::string_view w, const char* one_shot, std::string_view choices,
                         Switch& out);

// `text` from `word` (which points into it) to its end; and a text with its spaces trimmed.
std::string_view rest_from(std::string_view text, std::string_view word);
std::string trimmed(std::string_view text);
// "" when the HUD font draws every character of `text` (a caption, a label), else what is not,
// e.g. "caption: U+263A '\xe2\x98\xba' is not in the HUD font".
std::string drawable_text(const std::string& text, const char* what);

}  // namespace gd
