// Lecture scenes: scenario scripts in a folder (assets/scenes/*.txt), listed for the viewer's
// number keys and help overlay. A lecturer adds one by dropping a file there.
#pragma once

#include <string>
#include <vector>

namespace gd {

struct SceneFile {
  std::string path;
  std::string title;  // the first line's comment ("# Gimbal lock" -> "Gimbal lock"), else the name
};

// The *.txt files in `dir`, sorted by file name (so "01-...", "02-..." set the key numbers).
// An absent or unreadable folder gives an empty list.
std::vector<SceneFile> list_scenes(const std::string& dir);

}  // namespace gd
