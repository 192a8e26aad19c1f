// See confined_fs.h. tinygltf calls these through plain function pointers from inside the shared
// library, so nothing here may throw: every function catches everything and reports failure
// instead.
#include "asset/confined_fs.h"

#include <sys/stat.h>

#include <climits>
#include <cstdlib>
#include <vector>

#include "asset/file_read.h"
#include "asset/limits.h"
#include "asset/uri_policy.h"

namespace gd::asset {

namespace {

// realpath(3) of an existing path, or "" when it cannot be resolved.
std::string resolve(const std::string& path) {
  char* r = ::realpath(path.c_str(), nullptr);
  if (!r) return std::string();
  std::string out(r);
  std::free(r);
  return out;
}

bool is_inside(const std::string& folder, const std::string& path) {
  if (folder == "/") return path.size() > 1 && path[0] == '/';
  return path.size() > folder.size() + 1 && path.compare(0, folder.size(), folder) == 0 &&
         path[folder.size()] == '/';
}

bool file_exists(const std::string& abs_filename, void* user) {
  try {
    auto* fs = static_cast<ConfinedFs*>(user);
    std::string why;
    const std::string real = confined_path(*fs, abs_filename, &why);
    if (real.empty()) {
      if (!why.empty()) fs->last_refusal = why;
      return false;
    }
    struct stat st {};
    return ::stat(real.c_str(), &st) == 0 && S_ISREG(st.st_mode);
  } catch (...) {
    return false;
  }
}

// No expansion of '~' or environment variables: a URI is not a shell word.
std::string expand_file_path(const std::string& path, void*) { return path; }

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                     void* user) {
  try {
    auto* fs = static_cast<ConfinedFs*>(user);
    std::string why;
    const std::string real = confined_path(*fs, path, &why);
    if (real.empty()) {
      fs->last_refusal = why;
      if (err) *err += why + "\n";
      return false;
    }
    // A buffer file larger than all buffers may be is refused before it is read into memory.
    if (!read_regular_file(real, kMaxBufferBytes, *out, why)) {
      if (err) *err += path + ": " + why + "\n";
      return false;
    }
    return true;
  } catch (...) {
    if (err) *err += "out of memory reading " + path + "\n";
    return false;
  }
}

bool write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&,
                      void*) {
  if (err) *err += "writing files is disabled\n";
  return false;
}

}  // namespace

std::string confined_path(const ConfinedFs& fs, const std::string& path, std::string* why) {
  if (fs.base_dir.empty()) {
    // "Not there" rather than a refusal: tinygltf then reports "File not found : NAME".
    if (why)
      *why = "external file " + path + " refused: no external files when loading from memory";
    return std::string();
  }
  const std::string prefix = fs.base_dir.back() == '/' ? fs.base_dir : fs.base_dir + "/";
  if (path.size() <= prefix.size() || path.compare(0, prefix.size(), prefix) != 0) {
    // tinygltf also tries "./NAME"; that lookup in the working directory is never allowed (unless
    // the base folder is "." itself, and then it is the same path).
    if (why) why->clear();
    return std::string();
  }
  std::string rule;
  if (!is_confined_relative_path(path.substr(prefix.size()), &rule)) {
    if (why) *why = "external file " + path + " refused: " + rule;
    return std::string();
  }
  const std::string real_base = resolve(fs.base_dir);
  const std::string real = resolve(path);
  if (real_base.empty() || real.empty()) {
    if (why) why->clear();  // does not exist: tinygltf says "File not found"
    return std::string();
  }
  if (!is_inside(real_base, real)) {
    if (why)
      *why = "external file " + path + " refused: it resolves to " + real +
             ", outside the model's folder";
    return std::string();
  }
  return real;
}

tinygltf::FsCallbacks confined_fs_callbacks(ConfinedFs* fs) {
  tinygltf::FsCallbacks cb{};
  cb.FileExists = &file_exists;
  cb.ExpandFilePath = &expand_file_path;
  cb.ReadWholeFile = &read_whole_file;
  cb.WriteWholeFile = &write_whole_file;
  cb.user_data = fs;
  return cb;
}

}  // namespace gd::asset
