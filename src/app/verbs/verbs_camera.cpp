// Verbs that move the orbit camera: named views, and the relative moves of the mouse.
#include <algorithm>

#include "app/verbs/verb_args.h"
#include "app/verbs/verbs.h"
#include "core/angles.h"

namespace gd::verbs {

namespace {

std::optional<Camera> named_view(std::string_view name) {
  if (name == "front") return Camera{0.0, 0.0, 4.2};
  if (name == "side") return Camera{90.0, 0.0, 4.2};
  if (name == "top") return Camera{180.0, 89.0, 4.2};  // from above, nose up the screen
  if (name == "three-quarter") return Camera{};
  return std::nullopt;
}

std::string parse_view(const Verb::Words& a, std::string_view, Command& c) {
  if (a.size() == 1) {
    const auto v = named_view(a[0]);
    if (!v) return "bad view " + quoted(a[0]) + ": expected front, side, top or three-quarter";
    c.vec = {v->yaw_deg, v->pitch_deg, v->distance};
    return {};
  }
  if (a.size() != 3)
    return "'view' takes a name (front|side|top|three-quarter) or YAW PITCH DISTANCE";
  const auto yaw = parse_number(a[0], 360.0);
  const auto pitch = parse_number(a[1], 89.0);
  const auto dist = parse_number(a[2], 100.0);
  if (!yaw) return "bad view yaw " + quoted(a[0]) + ": expected degrees from -360 to 360";
  if (!pitch) return "bad view pitch " + quoted(a[1]) + ": expected degrees from -89 to 89";
  if (!dist || *dist < 1.0)
    return "bad view distance " + quoted(a[2]) + ": expected a number from 1 to 100";
  c.vec = {*yaw, *pitch, *dist};
  return {};
}

void apply_view(DemoState& s, const Command& c) {
  s.camera = {c.vec.x, c.vec.y, c.vec.z};
  // The view the step's captions are written for (DemoState::caption_view).
  s.caption_view = s.camera;
}

std::string parse_orbit(const Verb::Words& a, std::string_view, Command& c) {
  if (auto e = expect_args("orbit", 2, a, "orbit DYAW DPITCH in degrees"); !e.empty()) return e;
  const auto yaw = parse_number(a[0], 360.0), pitch = parse_number(a[1], 180.0);
  if (!yaw) return "bad orbit yaw " + quoted(a[0]) + ": expected degrees from -360 to 360";
  if (!pitch) return "bad orbit pitch " + quoted(a[1]) + ": expected degrees from -180 to 180";
  c.vec = {*yaw, *pitch, 0.0};
  return {};
}

void apply_orbit(DemoState& s, const Command& c) {
  s.camera.yaw_deg = wrap_deg(s.camera.yaw_deg + c.vec.x);
  s.camera.pitch_deg = std::clamp(s.camera.pitch_deg + c.vec.y, -89.0, 89.0);
}

std::string parse_zoom(const Verb::Words& a, std::string_view, Command& c) {
  if (auto e = expect_args("zoom", 1, a, "zoom FACTOR"); !e.empty()) return e;
  const auto f = parse_number(a[0], 10.0);
  if (!f || *f < 0.1)
    return "bad zoom " + quoted(a[0]) + ": expected a distance factor from 0.1 to 10";
  c.factor = *f;
  return {};
}

void apply_zoom(DemoState& s, const Command& c) {
  // A distance already outside the wheel's range (a scripted view) is kept, not snapped.
  s.camera.distance =
      std::clamp(s.camera.distance * c.factor, std::min(kMinViewDistance, s.camera.distance),
                 std::max(kMaxViewDistance, s.camera.distance));
}

}  // namespace

const std::vector<Verb>& camera() {
  static const std::vector<Verb> rows = {
      state_verb("view", "front|side|top|three-quarter or YAW PITCH DISTANCE",
                 "camera: a named view, or yaw and pitch in degrees and the distance", parse_view,
                 apply_view),
      state_verb("orbit", "DYAW DPITCH", "turn the camera by degrees (the mouse drag)", parse_orbit,
                 apply_orbit),
      state_verb("zoom", "FACTOR", "camera distance times FACTOR, 0.1 to 10 (the mouse wheel)",
                 parse_zoom, apply_zoom),
  };
  return rows;
}

}  // namespace gd::verbs
