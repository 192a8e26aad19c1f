// Reading whole files from disk, for the model itself and for the external files it names.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace gd::asset {

// Reads the regular file at `path` (at most max_bytes). Returns false and a short reason ("No such
// file or directory", "is a directory, not a file", "is larger than ...") instead of throwing,
// because it is also called from inside tinygltf through a C-style callback.
bool read_regular_file(const std::string& path, std::size_t max_bytes,
                       std::vector<unsigned char>& out, std::string& why);

}  // namespace gd::asset
