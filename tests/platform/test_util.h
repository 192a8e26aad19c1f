// Helpers shared by the platform tests.
#pragma once

#include <dirent.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace gd::test {

// A fresh folder under /tmp, removed with its files when the object goes.
class TempDir {
 public:
  TempDir() {
    char name[] = "/tmp/gimbal-platform-test-XXXXXX";
    if (mkdtemp(name) != nullptr) path_ = name;
  }
  ~TempDir() {
    for (const std::string& f : files()) std::remove((path_ + "/" + f).c_str());
    rmdir(path_.c_str());
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

  // Names in the folder, "." and ".." left out.
  std::vector<std::string> files() const {
    std::vector<std::string> out;
    if (DIR* dir = opendir(path_.c_str())) {
      while (dirent* e = readdir(dir)) {
        const std::string name = e->d_name;
        if (name != "." && name != "..") out.push_back(name);
      }
      closedir(dir);
    }
    return out;
  }

 private:
  std::string path_;
};

struct Rgba {
  std::uint8_t r, g, b, a;
  bool operator==(const Rgba& o) const { return r == o.r && g == o.g && b == o.b && a == o.a; }
};

inline Rgba pixel_at(const std::vector<std::uint8_t>& rgba, int width, int x, int row) {
  const std::size_t i = (static_cast<std::size_t>(row) * width + x) * 4;
  return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

inline std::string to_string(const Rgba& p) {
  return "(" + std::to_string(p.r) + ", " + std::to_string(p.g) + ", " + std::to_string(p.b) +
         ", " + std::to_string(p.a) + ")";
}

}  // namespace gd::test

namespace gd::test {

// A PNG decoded to RGBA8, top-down as stored (png_read.cpp: libspng, strict). On failure width
// and height are 0 and `error` says why.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
  std::string error;
};
Image read_png(const std::string& path);

}  // namespace gd::test
