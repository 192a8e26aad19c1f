// gimbal-demo: read the command line, build the starting state from a script, then either print
// the state, render it headless, or open the viewer window.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "app/scenes/script.h"
#include "app/screen/frame_builder.h"
#include "app/screen/layout.h"
#include "app/session/cli.h"
#include "app/session/data_paths.h"
#include "app/state/state.h"
#include "app/verbs/command.h"
#include "app/verbs/keymap.h"
#include "asset/fit.h"
#include "asset/gltf_loader.h"
#include "platform/heap.h"
#include "run_batch.h"
#include "run_headless.h"
#if GIMBAL_HAVE_GLFW
#include "viewer/viewer.h"
#endif

namespace {

int print_state(const gd::Options& o) {
  const gd::Script script = gd::load_script(o.script, gd::Mode::Euler);
  gd::DemoState state;
  int skipped = 0;
  gd::run_script(script, state, [&](const gd::DemoState&, const std::string&) { ++skipped; });
  if (skipped)
    std::fprintf(stderr, "%s: %d screenshot line(s) skipped: --print-state renders nothing\n",
                 o.script.c_str(), skipped);
  std::fputs(gd::state_json(state).c_str(), stdout);
  return 0;
}

int print_layout(const gd::Options& o) {
  gd::DemoState state;
  if (!o.script.empty()) {
    const gd::Script script = gd::load_script(o.script, gd::Mode::Euler);
    gd::run_script(script, state, [](const gd::DemoState&, const std::string&) {});
  }
  gd::Overlay overlay;
  overlay.scenes = gd::scene_titles();
  // The model frames the stage (how far it reaches), as in the image of the same state.
  overlay.model_reach = gd::asset::reach(gd::load_model(gd::model_path(o)));
  const auto frames = gd::build_frames(state, *gd::hud_font(), o.width, o.height, overlay);
  std::fputs(gd::layout_json(gd::screen_layout(frames, o.width, o.height)).c_str(), stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  gd::keep_freed_memory();
  // 1. Command line.
  const gd::CliResult cli = gd::parse_cli(std::vector<std::string>(argv + 1, argv + argc));
  if (!cli.options) {
    std::fprintf(stderr, "gimbal-demo: %s\n", cli.error.c_str());
    return 2;
  }
  gd::Options o = *cli.options;
  if (o.help) {
    std::fputs(gd::help_text().c_str(), stdout);
    return 0;
  }
  if (o.commands) {
    std::fputs(gd::verb_listing().c_str(), stdout);
    return 0;
  }
  if (o.key_table) {
    std::fputs(gd::key_table_listing().c_str(), stdout);
    return 0;
  }
  if (o.version) {
    std::printf("gimbal-demo %s\n", GIMBAL_VERSION);
    return 0;
  }
  // 2. State from the script, then the chosen output.
  try {
    if (o.scene) o.script = gd::scene_script(o.scene);  // a bundled scene is played as a script
    if (!o.batch.empty()) return gd::run_batch(o);
    if (o.print_state) return print_state(o);
    if (o.print_layout) return print_layout(o);
    if (o.headless) return gd::run_headless(o);
#if GIMBAL_HAVE_GLFW
    return gd::run_viewer(o, gd::model_path(o), gd::scenes_path());
#else
    std::fprintf(stderr,
                 "gimbal-demo: this build has no window viewer (configured without GLFW); use "
                 "--headless --out FILE.png\n");
    return 1;
#endif
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gimbal-demo: %s\n", e.what());
    return 1;
  }
}
