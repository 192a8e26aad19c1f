// The screenshot key's files: gimbal-demo-0001.png, -0002, ... in a folder, never overwriting.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gd {

// Writes the image (bottom-up RGBA, as read back) completely under a private name in `dir`, then
// gives it the first free name PREFIX-NNNN.png with a rename that refuses to replace a file
// (renameat2 RENAME_NOREPLACE, or link() where that is missing), so a file that appears at the
// same moment, or an older screenshot, is never overwritten and no reader sees a half-written
// image. `hint` is the number to try first (pass the last one written + 1). Returns the path.
// Throws OutputError when the folder is not writable or all 9999 names are taken.
std::string save_numbered_png(const std::string& dir, const std::string& prefix, int width,
                              int height, const std::vector<std::uint8_t>& rgba_bottom_up,
                              int& hint);

}  // namespace gd
