// The lecture viewer in a web page: the same Session, frame builder and renderer as the desktop
// window (viewer/viewer.cpp), driven by the browser's animation frames and the page's events
// (web/page.js). Input changes the state; frame() only reads it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/scenes/script.h"
#include "app/screen/frame_builder.h"
#include "app/screen/grab_view.h"
#include "app/session/session.h"
#include "app/verbs/keymap.h"
#include "app/verbs/pointer_map.h"
#include "asset/model.h"
#include "render/renderer.h"
#include "viewer/frame_clock.h"

namespace gd {

class WebApp {
 public:
  // A WebGL 2 context must be current. Throws LoadError, ScriptError or RenderError.
  WebApp(const std::string& model_path, const std::string& scenes_dir);

  // One animation frame at `now` seconds: script time passes, and the canvas (`width` x
  // `height` pixels) is drawn if anything changed. Returns whether a frame was drawn.
  bool frame(double now, int width, int height);
  long long frames() const { return frames_; }

  // A command line, as a script line runs (more than one line: all of them, checked first).
  // Returns "" or the message a script would print.
  std::string run(const std::string& text);
  // A whole script run at once from the default state, as --print-state and --headless do.
  std::string run_script(const std::string& text, const std::string& name);
  // A script played as a scene (a dropped .txt): its steps and animations in time.
  std::string play(const std::string& text, const std::string& name);
  // Bundled scene `scene` at step `step` (0: its start), as a deep link opens it.
  std::string open(int scene, int step);
  // Another model from a file; on failure the message, and the old model stays.
  std::string load_model(const std::string& path);

  // Key (KeyboardEvent.code), pointer, orbit and wheel, as the desktop window maps them.
  void key(const std::string& code, Mods mods, KeyEvent event);
  // The mouse or one finger (PointerMap): (x, y) in canvas pixels from the top left, of the
  // canvas last drawn.
  enum class PointerEvent { Press, Move, Release };
  void pointer(PointerEvent e, PointerMap::Button b, bool shift, const glm::dvec2& at);
  // An orbit by (dx, dy) pixels (two fingers' midpoint).
  void drag(double dx, double dy);
  void wheel(double notches);

  std::vector<std::string> scene_titles() const { return overlay_.scenes; }
  std::string state_json() const;
  std::string layout_json(int width, int height) const;
  // "scene=6&step=3" while a lecture scene plays, else "".
  std::string address() const;
  // The passing message on the canvas now (a loader's error, a key's note), "" once it has gone:
  // at the first frame 4 s after it came (a note: 2 s).
  const std::string& message() const { return message_; }

  // The GL objects were lost with the context: made again from the kept model.
  void context_restored();
  void redraw() { dirty_ = true; }
  // While held, no script time passes (animations and scrolling plots stand still): a test
  // compares one frame with the native render of the same script.
  void hold(bool on) { held_ = on; }

  // What the page must do after a frame: a PNG or a recording's start or stop (the page holds
  // the canvas and the browser's downloads). Taken once.
  struct PageAction {
    enum class Kind { SavePng, RecordStart, RecordStop } kind;
    std::string name;
  };
  std::vector<PageAction> take_page_actions();

 private:
  void take_result(const Session::Result& r);
  void show(const std::string& message);
  static void run_script_lines(const Script& script, DemoState& state);

  std::shared_ptr<const FontFace> font_;
  Model model_;  // kept: a lost context is restored from it
  std::unique_ptr<Renderer> renderer_;
  Session session_;
  Overlay overlay_;
  FrameClock clock_;
  double now_ = 0.0;
  std::string message_, last_status_;
  double message_until_ = 0.0;
  bool dirty_ = true;
  bool screenshot_ = false;  // the next frame is drawn without the status lines and saved
  bool recording_ = false;
  bool held_ = false;
  int next_number_ = 1;
  long long frames_ = 0;
  int last_width_ = 0, last_height_ = 0;
  std::vector<PageAction> actions_;
  GrabView grab_view_;
  PointerMap pointer_;  // uses grab_view_ and the last drawn size
};

}  // namespace gd
