// gimbal-demo --headless --batch LIST: many scripts rendered in one process, one context, the
// shaders compiled once. Each script starts from the default state with nothing kept from the
// one before (state, plot history, trails, the help overlay), so its image is the one a one-shot
// `--headless --script S --out O` gives, pixel for pixel (tests/golden checks every golden both
// ways).
#pragma once

#include "app/session/cli.h"

namespace gd {

// Prints each failing entry as one line on stderr and `N rendered, M failed` last on stdout.
// Returns 0 only if none failed. Throws (BatchListError, ContextError, OutputError for an
// --out-dir that cannot be made or written) when the batch cannot start at all.
int run_batch(const Options& o);

}  // namespace gd
