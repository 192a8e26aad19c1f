// What the viewer does with a command, without the window: the demo state, the script or scene
// being played, and the commands that act beyond the state (quit, screenshot, scenes, steps).
// The viewer feeds it key and mouse commands and time, and draws state(); tests drive it the same
// way with no window at all.
//
// A scene's steps are absolute: each `step` has the state the script gives there, computed when
// the scene starts, and reaching it (forwards or back) shows exactly that, whatever keys were
// pressed before. Keys still act between steps; a key that changes the state while a scene plays
// first takes the scene to its next step, so that no later line runs on a state it was not
// written for.
#pragma once

#include <string>
#include <vector>

#include "app/scenes/lecture_scenes.h"
#include "app/scenes/player.h"
#include "app/verbs/keymap.h"

namespace gd {

class Session {
 public:
  explicit Session(std::vector<SceneFile> scenes = {});

  const DemoState& state() const { return state_; }
  const std::vector<SceneFile>& scenes() const { return scenes_; }
  std::vector<std::string> scene_titles() const;

  // Plays a script from the current state (the --script file: it sets the starting state, and
  // its waits, steps and animations play as in a scene).
  void play(Script script);
  // The --script file edited: played again from the same start, back at the step it was at.
  // False (nothing changes) while a lecture scene plays instead.
  bool reload(Script script);

  struct Result {
    bool changed = false;               // redraw
    bool quit = false;                  // close the window
    std::string screenshot;             // non-empty: write one; "*" means the next numbered file
    std::string message;                // show briefly: an error, a missing scene
    std::string note;                   // show briefly: what a key changed ("frame: local")
    std::vector<DriverAction> records;  // record start / stop: the key, or script lines
  };
  // One key or mouse input (app/verbs/keymap.h): a state command, or an action of the viewer's.
  Result handle(const Input& in);
  Result handle(const Command& c);
  // A script line given on its own (the web page's command box, a deep link): as handle, but the
  // caption goes with it as a script's does (a `caption` line shows, a `mode` line takes it along).
  Result run_line(const Command& c);
  Result act(const DriverAction& a);

  // Lets `ticks` ticks of script time pass. Script screenshot lines call `shot`. A script error
  // stops the script and comes back as the message.
  Result advance(long long ticks, const ScreenshotFn& shot);

  // Shows `s` with nothing playing: a script run whole at once, as --print-state and --headless
  // give its end (the web page's gimbal.script()).
  void show(const DemoState& s);
  // Straight to step `n` of the scene or script being played (0: its start; past the last: its
  // end), as a deep link opens it; nothing when none plays.
  Result open_step(int n);
  // The lecture scene being played (1-based; 0: none, or the --script file) and the steps
  // reached in it: what a web page's address shows (src/web/).
  int scene() const { return scene_; }
  int steps_done() const { return player_.empty() ? 0 : player_.steps_done(); }

  // Whether time must pass for the script to go on (animation or wait): keep drawing frames.
  // Nothing else moves the plots, so a resting chart needs none.
  bool needs_time() const;

  // One line on the scene being played, e.g. "scene 2/5 Example 3.1 | step 2/6: Space"; empty
  // when none plays.
  std::string status() const;

 private:
  Result run(const Command& c, bool script_line);
  Result start_scene(int number);
  Result choose_scene(const DriverAction& a);
  void start(Script script);
  Result step_forward();
  Result step_back();
  void go_to_step(int n);  // 0: the start (plays from there), total + 1: the end
  bool playing() const;    // a scene or script runs between two steps

  std::vector<SceneFile> scenes_;
  DemoState state_;
  Player player_;
  int scene_ = 0;                   // 1-based; 0 when the player holds the --script file or nothing
  DemoState start_;                 // where the script starts
  std::vector<DemoState> at_step_;  // the state at each step, then at the end
};

}  // namespace gd
