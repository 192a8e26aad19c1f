// Writing a readback as a PNG file, atomically: the file at PATH is either the old one, or absent,
// or the complete new image; never half-written.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace gd {

// The file could not be written; what() is one line, "PATH: cannot write (REASON)".
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes a width x height RGBA image given bottom-up (row 0 is the bottom, as glReadPixels gives
// it) as a top-down PNG: every row unfiltered, one zlib stream from libdeflate at
// compression_level (0 stores, 1 the default and fastest that compresses, up to 9). The image
// goes to "PATH.tmp-PID-N" in the same folder and is renamed onto PATH, so PATH's folder must be
// writable. Throws std::invalid_argument if the sizes do not match (rgba.size() != width * height
// * 4, a side < 1 or > 16384) or the level is not 0..9, OutputError if the file cannot be written
// (nothing is left behind then).
void write_png(const std::string& path, int width, int height,
               const std::vector<std::uint8_t>& rgba_bottom_up, int compression_level = 1);
// The same, reusing the buffer for the rows PNG compresses (no second image-sized allocation): it
// is left in an unspecified state. With `height` bytes of spare capacity, as Offscreen::read_rgba
// gives, nothing of the image's size is allocated at all.
void write_png(const std::string& path, int width, int height,
               std::vector<std::uint8_t>&& rgba_bottom_up, int compression_level = 1);

}  // namespace gd
