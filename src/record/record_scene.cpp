#include "record/record_scene.h"

#include <signal.h>

#include <memory>

#include "app/scenes/player.h"
#include "record/interrupt.h"
#include "record/progress.h"
#include "record/threaded_sink.h"

namespace gd {

namespace {

constexpr double kFinalHoldSeconds = 2.0;

[[noreturn]] void interrupted(const std::string& path, int sig) {
  throw RecordError(path + ": interrupted by " + (sig == SIGINT ? "SIGINT" : "SIGTERM") +
                    "; the partial recording was removed");
}

}  // namespace

RecordRequest record_request(const Options& o) {
  RecordRequest r;
  r.sink.path = o.record;
  r.sink.width = o.width;
  r.sink.height = o.height;
  r.sink.fps = o.fps;
  r.timing.fps = o.fps;
  r.timing.step_hold_seconds = o.step_hold;
  r.timing.final_hold_seconds = kFinalHoldSeconds;
  return r;
}

void check_recording(const RecordRequest& request) { check_sink(request.sink); }

long long record_scene(const RecordRequest& request, const Script& script, DemoState& state,
                       const DrawFn& draw, const ScreenshotFn& shot) {
  const std::string& path = request.sink.path;
  const StopSignals signals;
  const long long total = count_frames(script, state, request.timing);
  if (const int sig = signals.caught()) interrupted(path, sig);

  // Encoding on its own thread: the next frame is drawn while this one is encoded.
  const std::unique_ptr<FrameSink> sink = std::make_unique<ThreadedSink>(open_sink(request.sink));
  Player player(script);
  SceneClock clock(player, state, request.timing, shot);
  Progress progress(path, total, request.sink.fps);
  std::vector<std::uint8_t> frame;
  while (clock.next()) {
    // An unchanged state draws the same pixels: a wait or a hold costs only its encoding.
    if (clock.changed() || frame.empty()) frame = draw(state);
    sink->add_frame(frame);
    progress.update(clock.frame() + 1);
    if (const int sig = signals.caught()) {
      sink->abort();
      interrupted(path, sig);
    }
  }
  sink->finish();
  progress.done();
  return sink->frames();
}

}  // namespace gd
