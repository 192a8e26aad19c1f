// Names for GL and EGL enum values in error messages: one table per kind of value, looked up the
// same way everywhere.
#pragma once

#include <cstdio>
#include <string>

namespace gd {

struct EnumName {
  unsigned code;
  const char* name;
};
#define GD_ENUM_NAME(e) \
  ::gd::EnumName { static_cast<unsigned>(e), #e }

// The name of `code` in `table`, else "KIND 0xNNNN".
template <size_t N>
std::string enum_name(const EnumName (&table)[N], unsigned code, const char* kind) {
  for (const EnumName& n : table)
    if (n.code == code) return n.name;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%s 0x%04X", kind, code);
  return buf;
}

}  // namespace gd
