// gimbal-demo --headless: render the scripted state with no window and write PNG files.
#pragma once

#include "app/session/cli.h"

namespace gd {

// Throws (LoadError, ScriptError, ContextError, RenderError, OutputError) with one-line messages.
int run_headless(const Options& o);

}  // namespace gd
