#include "app/session/data_paths.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "app/scenes/lecture_scenes.h"

#ifndef GIMBAL_DATA_FROM_BIN
#error "GIMBAL_DATA_FROM_BIN must be defined by src/app/CMakeLists.txt"
#endif

namespace gd {

namespace fs = std::filesystem;

std::string asset_dir() {
  if (const char* dir = std::getenv("GIMBAL_ASSET_DIR"); dir && *dir) return dir;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec)
    throw std::runtime_error("cannot find the program's own path (/proc/self/exe: " + ec.message() +
                             "); set GIMBAL_ASSET_DIR to its data folder");
  return (exe.parent_path() / GIMBAL_DATA_FROM_BIN).lexically_normal().string();
}

std::string model_path(const Options& o) {
  if (!o.model.empty()) return o.model;
  return asset_dir() + "/aircraft.glb";
}

std::string scenes_path() { return asset_dir() + "/scenes"; }

std::vector<std::string> scene_titles() {
  std::vector<std::string> titles;
  for (const SceneFile& f : list_scenes(scenes_path())) titles.push_back(f.title);
  return titles;
}

std::string scene_script(int number) {
  const std::string dir = scenes_path();
  const std::vector<SceneFile> scenes = list_scenes(dir);
  const int n = static_cast<int>(scenes.size());
  if (number < 1 || number > n)
    throw std::runtime_error("--scene " + std::to_string(number) + ": " + dir + " has " +
                             (n == 1 ? "1 lecture scene" : std::to_string(n) + " lecture scenes"));
  return scenes[static_cast<size_t>(number - 1)].path;
}

}  // namespace gd
