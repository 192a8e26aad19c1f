// gimbal-demo --headless --record OUT: a scene played in scene time (record/scene_clock.h), each
// frame drawn by the caller and streamed to a sink (record/frame_sink.h).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "app/scenes/script.h"
#include "app/session/cli.h"
#include "app/state/state.h"
#include "record/frame_sink.h"
#include "record/scene_clock.h"

namespace gd {

struct RecordRequest {
  SinkSpec sink;
  RecordTiming timing;
};

// From --record, --size, --fps and --step-hold.
RecordRequest record_request(const Options& o);

// What can be wrong before anything is opened (check_sink). Throws RecordError.
void check_recording(const RecordRequest& request);

// Draws a state and reads it back: width * height * 4 bytes RGBA, bottom-up.
using DrawFn = std::function<std::vector<std::uint8_t>(const DemoState&)>;

// Plays `script` from `state` and records it. The script is first played through without
// drawing (for the frame count, and so that a run-time script error stops it before any file
// exists); then every frame whose state changed is drawn, and every frame goes to the sink.
// SIGINT or SIGTERM stops it: the temporary file is removed and RecordError says so. Throws
// RecordError, ScriptError, and whatever `draw` or `shot` throw; no file is left then.
// Returns the number of frames written.
long long record_scene(const RecordRequest& request, const Script& script, DemoState& state,
                       const DrawFn& draw, const ScreenshotFn& shot);

}  // namespace gd
