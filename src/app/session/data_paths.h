// Where the program's bundled data is: assets/ of the source tree (aircraft.glb, scenes/*.txt),
// installed as <prefix>/share/gimbal-demo/.
//
// The folder is found relative to the running executable (/proc/self/exe, symlinks resolved), so
// an installed prefix can be moved or copied as a whole and still works:
//   installed:  <prefix>/bin/gimbal-demo  ->  <prefix>/share/gimbal-demo/
//   build tree: build/src/gimbal-demo     ->  build/share/gimbal-demo, which CMake makes a
//               symbolic link to the source tree's assets/ (cmake/Install.cmake)
// The relative step (GIMBAL_DATA_FROM_BIN, "../share/gimbal-demo" for the usual GNUInstallDirs)
// is computed by CMake from CMAKE_INSTALL_BINDIR and CMAKE_INSTALL_DATADIR.
//
// GIMBAL_ASSET_DIR in the environment, when set and not empty, replaces the whole folder: a
// lecturer's own aircraft.glb and scenes/ without reinstalling. Nothing else is looked at: no
// compiled-in source path, so a copied binary without its data fails with a message naming the
// file it looked for.
#pragma once

#include <string>
#include <vector>

#include "app/session/cli.h"

namespace gd {

// $GIMBAL_ASSET_DIR, else <the executable's folder>/GIMBAL_DATA_FROM_BIN, lexically normalised.
// Throws std::runtime_error if the executable's own path cannot be read.
std::string asset_dir();

// The bundled aircraft unless --model names another file.
std::string model_path(const Options& o);

// The lecture scenes folder (<asset_dir>/scenes) and the titles of the scenes in it, in number-key
// order.
std::string scenes_path();
std::vector<std::string> scene_titles();

// The script of bundled lecture scene `number` (1-based, the viewer's number key). Throws
// std::runtime_error naming the folder when there is no such scene.
std::string scene_script(int number);

}  // namespace gd
