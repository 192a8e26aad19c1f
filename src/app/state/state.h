// Everything the demo shows, as plain data. Commands change it; the renderer and the HUD only
// read it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/complex2d.h"
#include "core/euler.h"
#include "core/frame.h"
#include "core/matrix_model.h"
#include "core/quaternion_model.h"

#include "app/state/motion_types.h"

namespace gd {

// Split: the Euler stack (left) and the accumulated quaternion (right) side by side, both driven
// by the same nudges; each keeps its own orientation. Complex: the lecture's section 5, complex
// numbers turning a figure in the plane (the 3D orientation waits, untouched).
enum class Mode { Euler, Quaternion, Matrix, Split, Complex };
const char* mode_name(Mode m);  // "euler", "quaternion", "matrix", "split", "complex"

// Script time advances in ticks of 1/60 s, in the window as headless, so an animated scene ends
// in the same state however fast it was drawn.
constexpr int kTicksPerSecond = 60;

// A timed command in progress; each `tick` command advances it by one tick. Sweeps and
// interpolations are computed from their start, so the last tick gives exactly the state the
// untimed command would have given.
struct Animation {
  enum class Kind {
    Sweep,        // the stack turns `gimbal` and/or quaternion and matrix rotate about `axis`
    Count,        // `count` rotations about `axis`, spread evenly over the ticks (matrix drift)
    Interpolate,  // the stack's angles lerp to angles1; the quaternion follows plan.method
    ComplexTurn,  // z turns by `degrees` from z0 (complex mode)
    Spin,         // the body turns `degrees` about plan.axis at a steady rate
    Drag,         // the cursor moves from drag_from to drag_to (app/state/drag.h)
  };
  Kind kind = Kind::Sweep;
  int ticks = 1;  // in all
  int done = 0;
  std::optional<Gimbal> gimbal;
  std::optional<Axis> axis;
  std::optional<glm::dvec3> free_axis;  // rotate axis X Y Z: instead of `axis`
  Complex z0{1.0, 0.0};
  Frame frame = Frame::Global;
  double degrees = 0.0;
  std::uint64_t count = 0;
  EulerAngles angles0{0.0}, angles1{0.0};
  QuaternionModel quat0;
  MatrixModel matrix0;
  glm::quat quat1{1.0f, 0.0f, 0.0f, 0.0f};
  // Spins and interpolation methods (app/state/motion_types.h).
  MotionPlan plan;
  glm::dvec2 drag_from{0.5}, drag_to{0.5};
  double fraction() const { return static_cast<double>(done) / ticks; }
};

// A copy of an earlier orientation, drawn translucent (the three-orders scene, example 3.1).
struct Ghost {
  glm::mat3 r{1.0f};
  glm::vec3 at{0.0f};  // where it is drawn (world units; the aircraft sits at the origin)
  std::string label;
};
constexpr size_t kMaxGhosts = 8;
constexpr double kMaxGhostPlace = 2.5;  // each coordinate of a ghost's place, world units
constexpr size_t kMaxTrailPoints = 20000;
// The trail follows a point this far out along the nose axis (+Z), just ahead of the spinner.
constexpr float kNoseTip = 0.62f;

// Orbit camera around the origin. yaw 0, pitch 0 looks at the aircraft's nose from the front.
struct Camera {
  double yaw_deg = 35.0;
  double pitch_deg = 20.0;
  double distance = 4.2;
};
// The unit direction from the origin to the camera's eye (+Y up; yaw 0, pitch 0: +Z).
glm::dvec3 eye_direction(const Camera& c);
// The angle in degrees between the directions two cameras look from (their distances aside).
double view_angle_deg(const Camera& a, const Camera& b);
// How far the camera may turn from a caption's own view before the caption is marked Earlier: a
// view 10 degrees round still reads as "from the front".
constexpr double kCaptionViewDeg = 10.0;

// A drag on the 3D view by the mouse or a script's `drag` (app/state/drag.h): a ring grabbed
// turns that gimbal alone; anywhere else the arcball turns the body.
struct Drag {
  std::optional<Gimbal> ring;     // none: the arcball
  glm::dvec2 from{0.5}, to{0.5};  // 0..1 of the 3D view, x right, y down
  bool active = false;            // the button is down
  Mode mode = Mode::Euler;        // what the drag turns: the stack, or the quaternion and matrix
  EulerAngles angles0{0.0};       // the state where it started
  QuaternionModel quat0;
  MatrixModel matrix0;
  glm::dvec2 ring_velocity{0.0};  // ring: how the grabbed point moves, view units per radian
  double ring_degrees = 0.0;      // ring: the turn so far
  glm::dvec3 p0{0.0, 0.0, 1.0}, p1{0.0, 0.0, 1.0};  // arcball: sphere points (world, unit)
  glm::dquat dq{1.0, 0.0, 0.0, 0.0};                // arcball: the turn so far, in the frame's axes
  double asked_deg = 0.0;                           // arcball: its angle
  double refused_deg = 0.0;  // euler arcball: how far the stack is from the asked turn
};

struct DemoState {
  Mode mode = Mode::Euler;
  Frame frame = Frame::Global;
  EulerOrder order = default_order();
  EulerAngles angles{0.0};  // the gimbal stack, degrees: outer, middle, inner
  QuaternionModel quat;
  MatrixModel matrix;
  Camera camera;
  bool hud = true;
  float hud_scale = 1.0f;  // HUD size relative to the projector default
  std::string caption;     // one line shown on screen (presets)
  // The mode the caption was written for. Script lines carry it along with the mode, a key does
  // not (Session::run): the caption speaks of one mode's view (its axles, R <- dR R), so it
  // shows only while that mode does (caption_shown).
  Mode caption_mode = Mode::Euler;
  // A key or drag has moved the state since the caption was set: it may no longer hold, so it
  // shows as "Earlier: ..." (hud_caption) until a new caption or the step itself.
  bool caption_earlier = false;
  // The camera a `view` line of the step set: the step's captions were written for that view and
  // may speak of it ("from the front", "about the line of sight"). A key or drag that turns the
  // camera more than kCaptionViewDeg from it marks the caption Earlier (Session::run). None where
  // the step set no view (the Player clears it as it leaves a step): its captions hold from any
  // side.
  std::optional<Camera> caption_view;
  // Each of these shows on screen only when set.
  std::string note;          // a warning under the HUD, e.g. a nudge about an axis the order lacks
  bool help = false;         // the key overlay
  bool hud_compact = false;  // the main HUD panel shows the essentials only
  bool blank = false;        // the screen is black (a presenter remote's blank key)
  bool forms = false;        // the converter panel: one orientation in four forms
  // A vector under the sandwich product: v and q v q^-1 drawn from the origin.
  std::optional<glm::dvec3> vector;
  // Complex mode: z, and the last factor it was multiplied by (the HUD shows the product).
  Complex z{1.0, 0.0};
  std::optional<Complex> z_factor;
  Complex z_before{1.0, 0.0};
  bool follow = false;  // split: the stack follows the quaternion (the angles it would need)
  bool trail = false;   // record the nose tip of the stack and of the accumulated model
  std::vector<glm::vec3> trail_stack, trail_model;
  std::vector<Ghost> ghosts;
  std::optional<Animation> animation;
  std::optional<Drag> drag;     // the drag in progress, or the last one (shown until the next)
  std::optional<Gimbal> hover;  // the ring under the cursor (the viewer sets it)
  // Motion plots and the last interpolation (app/state/plot_history.h, app/verbs/verbs_motion.cpp).
  PlotKind plot = PlotKind::Off;
  PlotHistory history;
  std::optional<LastInterpolation> last_interpolation;

  // The current orientation, whatever the mode (split: the quaternion's).
  glm::mat3 orientation() const { return orientation_in(mode); }
  glm::quat orientation_quat() const { return orientation_quat_in(mode); }
  // The orientation of one model: the stack (euler), the quaternion (quaternion, split) or the
  // matrix. A split view shows the stack and the quaternion this way.
  glm::mat3 orientation_in(Mode m) const;
  glm::quat orientation_quat_in(Mode m) const;
  // The stack's angles in Euler and split modes; otherwise the current orientation decomposed in
  // `order`.
  EulerAngles display_angles() const;
};

// Whether the caption shows: there is one, and the mode it was written for is the one shown.
bool caption_shown(const DemoState& s);

// Everything back to the start state except the HUD's size and visibility (`defaults`, and every
// lecture scene's start).
void start_over(DemoState& s);

// One JSON object with mode, frame, order, angles, matrix (rows), quaternion, lock, errors.
std::string state_json(const DemoState& s);

}  // namespace gd
