// A value made from user input, or the reason it could not be made. Messages say what is wrong
// with the measured values; the caller adds where the input came from (FILE:LINE).
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace gd {

template <typename T>
struct Checked {
  std::optional<T> value;  // set when the input gave a value
  std::string error;       // set when it did not
  std::string note;        // set when the value needed a change first (e.g. normalised)

  explicit operator bool() const { return value.has_value(); }
};

template <typename T>
Checked<T> checked_error(std::string message) {
  Checked<T> c;
  c.error = std::move(message);
  return c;
}

}  // namespace gd
