// Internal error type of the loader. Code below gltf_loader.cpp reports a problem without knowing
// the file name; load_model() catches it and turns it into the one-line gd::LoadError "NAME:
// problem".
#pragma once

#include <stdexcept>
#include <string>

namespace gd::asset {

class Problem : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

[[noreturn]] void fail(const std::string& message);

// Collapses any run of control characters (newlines, tabs, ...) to one space, trims both ends and
// caps the length, so that a message built from file contents is always a single readable line.
std::string one_line(const std::string& text);

// The first non-blank line of a multi-line message (tinygltf accumulates errors one per line).
std::string first_line(const std::string& text);

// Quotes a string taken from the file for a message: at most 80 bytes, control characters escaped.
std::string quoted(const std::string& text);

}  // namespace gd::asset
