#include "app/scenes/lecture_scenes.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace gd {

namespace {

std::string title_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string first;
  std::getline(in, first);
  size_t i = 0;
  if (first.empty() || first[0] != '#') return file.stem().string();
  while (i < first.size() && (first[i] == '#' || first[i] == ' ' || first[i] == '\t')) ++i;
  std::string t = first.substr(i);
  while (!t.empty() && (t.back() == ' ' || t.back() == '\r' || t.back() == '\t')) t.pop_back();
  // Long titles are cut so the help overlay stays on screen.
  constexpr size_t kMaxTitle = 40;
  if (t.size() > kMaxTitle) t = t.substr(0, kMaxTitle - 3) + "...";
  return t.empty() ? file.stem().string() : t;
}

}  // namespace

std::vector<SceneFile> list_scenes(const std::string& dir) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path& p = it->path();
    if (p.extension() == ".txt" && it->is_regular_file(ec)) files.push_back(p);
  }
  std::sort(files.begin(), files.end(),
            [](const fs::path& a, const fs::path& b) { return a.filename() < b.filename(); });
  std::vector<SceneFile> scenes;
  for (const fs::path& p : files) scenes.push_back({p.string(), title_of(p)});
  return scenes;
}

}  // namespace gd
