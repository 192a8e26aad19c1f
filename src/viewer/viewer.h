// gimbal-demo without --headless: the lecture viewer in a GLFW window.
#pragma once

#include <string>

#include "app/session/cli.h"

namespace gd {

// Opens the window and runs until Esc or the window is closed (returns 0). Throws, with one-line
// messages, NoDisplayError (no display: the message points to --headless), ContextError,
// LoadError, ScriptError, RenderError, or std::runtime_error for a GL error in a frame.
int run_viewer(const Options& o, const std::string& model_path, const std::string& scenes_dir);

}  // namespace gd
