// Everything the demo shows, as plain data. Commands change it; the renderer and the HUD only
// read it.
#pragma once

#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/euler.h"
#include "core/frame.h"
#include "core/matrix_model.h"
#include "core/quaternion_model.h"

namespace gd {

enum class Mode { Euler, Quaternion, Matrix };
const char* mode_name(Mode m);  // "euler", "quaternion", "matrix"

// Orbit camera around the origin. yaw 0, pitch 0 looks at the aircraft's nose from the front.
struct Camera {
  double yaw_deg = 35.0;
  double pitch_deg = 20.0;
  double distance = 4.2;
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
  std::string caption;  // one line shown on screen (presets)

  // The current orientation, whatever the mode.
  glm::mat3 orientation() const;
  glm::quat orientation_quat() const;
  // The stack's angles in Euler mode; otherwise the current orientation decomposed in `order`.
  EulerAngles display_angles() const;
};

// One JSON object with mode, frame, order, angles, matrix (rows), quaternion, lock, errors.
std::string state_json(const DemoState& s);

}  // namespace gd
