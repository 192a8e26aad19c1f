// gimbal-demo --headless: render the scripted state with no window and write PNG files.
#pragma once

#include <string>
#include <vector>

#include "app/cli.h"

namespace gd {

// Throws (LoadError, ScriptError, ContextError, RenderError, OutputError) with one-line messages.
int run_headless(const Options& o);

// The bundled aircraft unless --model names another file.
std::string model_path(const Options& o);
// The lecture scenes folder (assets/scenes, or $GIMBAL_ASSET_DIR/scenes) and their titles.
std::string scenes_path();
std::vector<std::string> scene_titles();

}  // namespace gd
