// Writing a whole file atomically: the file at PATH is either the old one, or absent, or the
// complete new content; never half-written (a reader, or the next test, never sees a torn file).
#pragma once

#include <cstddef>
#include <string>

namespace gd {

// Writes `size` bytes to "PATH.tmp-PID-N" in PATH's folder and renames it onto PATH. Throws
// OutputError (platform/png_writer.h), "PATH: cannot write (REASON)", leaving nothing behind.
// No fsync: this protects against our own crash, not against losing power.
void write_file_atomic(const std::string& path, const unsigned char* bytes, std::size_t size);
void write_file_atomic(const std::string& path, const std::string& text);

}  // namespace gd
