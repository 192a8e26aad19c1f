#include "app/screen/stage.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "app/screen/hud.h"
#include "app/screen/palette.h"
#include "app/screen/scene_geometry.h"
#include "app/state/drag.h"
#include "core/matrix_model.h"

namespace gd {

namespace {

// Where body axis `a`'s arrow ends: the orientation's column (a drifted matrix's is longer or
// shorter than 1) at the view's body axis length.
glm::vec3 body_axis_tip(const DemoState& s, Mode shown, Axis a) {
  return s.orientation_in(shown) * axis_vector(a) * body_sizes(s, shown).body_axes;
}

// How far from the origin the aircraft of a quaternion or matrix view reaches: the model, and the
// nose trail just ahead of it, grown by a drifted matrix's longest column.
float aircraft_reach(const DemoState& s, Mode shown, float model_reach) {
  const glm::mat3 r = s.orientation_in(shown);
  const float stretch = std::max({glm::length(r[0]), glm::length(r[1]), glm::length(r[2]), 1.0f});
  return stretch * body_sizes(s, shown).aircraft *
         std::max(model_reach, kNoseTip / kGimbalBody.aircraft);
}

// What a quaternion or matrix view draws farthest out besides the aircraft (it has no rings and
// no stage sphere): the body axes' tips, the rotation axis's ends and its angle's arc, v, v' and
// the arc between them.
std::vector<glm::vec3> free_points(const DemoState& s, Mode shown) {
  const BodySizes body = body_sizes(s, shown);
  std::vector<glm::vec3> out;
  for (Axis a : {Axis::X, Axis::Y, Axis::Z}) out.push_back(body_axis_tip(s, shown, a));
  if (const std::optional<AngleArc> a = angle_arc(axis_angle_rotation(s, shown), body)) {
    out.push_back(a->axis * body.rotation_axis);
    out.push_back(-a->axis * body.rotation_axis);
    out.insert(out.end(), a->arc.begin(), a->arc.end());
  }
  if (s.vector) {
    const std::vector<glm::vec3> arc = vector_arc(*s.vector, s.orientation_quat_in(shown), 16);
    out.insert(out.end(), arc.begin(), arc.end());
  }
  return out;
}

// What the camera must keep in the free rectangle: the stage (rings, stand, arrows and their
// letters in any orientation: `radius` from the origin), the letters farther out (the world
// axes'), the aircraft and the ghosts (as far as the model reaches: Overlay::model_reach).
// `around`: the complex plane framed around the panels (framed_around), where each thing keeps off
// them on its own: the z arrow, which runs on past the disc, point by point, and the axes' ends
// that run on to it.
std::vector<Keep> keep_list(const FrameData& f, const DemoState& s, Mode shown,
                            const FontFace& font, float radius, float model_reach,
                            bool around = false) {
  std::vector<Keep> keep;
  // The sphere or disc itself, and each label with its own box where it could stand out of
  // that (a label near the origin stays well inside it).
  const glm::vec4 box(2.0f);
  if (s.mode == Mode::Complex) {
    // The plane faces the camera: its disc of `radius` spans exactly its four points on Re and
    // Im, where a sphere of that radius would project a fifth larger. One box (a group).
    for (const glm::vec3& p : {glm::vec3(radius, 0, 0), glm::vec3(-radius, 0, 0),
                               glm::vec3(0, radius, 0), glm::vec3(0, -radius, 0)})
      keep.push_back({p, 0.0f, box, 1});
    if (around) {
      const float re = static_cast<float>(s.z.real()), im = static_cast<float>(s.z.imag());
      for (int i = 0; i <= 8; ++i)
        keep.push_back({glm::vec3(re, im, 0.0f) * (static_cast<float>(i) / 8.0f), 0.0f, box});
      keep.push_back({glm::vec3(re, 0, 0), 0.0f, box});
      keep.push_back({glm::vec3(0, im, 0), 0.0f, box});
    }
  } else if (shown == Mode::Euler) {
    keep.push_back({glm::vec3(0.0f), radius, box});
  } else {
    for (const glm::vec3& p : free_points(s, shown)) keep.push_back({p, 0.0f, box});
  }
  for (const Label& l : f.labels)
    if (glm::length(l.world) > 0.5f * radius) keep.push_back({l.world, 0.0f, label_box(l, font)});
  if (s.mode == Mode::Complex) {
    // The figure, scaled by |z|, where it reaches past the disc.
    keep.push_back(
        {glm::vec3(0.0f), model_reach * kFigureSize * static_cast<float>(std::abs(s.z)), {}});
    return keep;
  }
  // The aircraft (in the gimbal, inside the stage) and the ghosts, by how far the model reaches
  // from its centre.
  if (shown != Mode::Euler)
    keep.push_back({glm::vec3(0.0f), aircraft_reach(s, shown, model_reach), glm::vec4(0.0f)});
  for (const Ghost& g : s.ghosts)
    keep.push_back({g.at, model_reach * kGimbalBody.aircraft, glm::vec4(0.0f)});
  return keep;
}

// The bounds on screen of the circle about the origin of radius `radius` spanned by the unit
// vectors e1 and e2.
Rect circle_rect(const FrameData& f, float radius, const glm::vec3& e1, const glm::vec3& e2) {
  const glm::mat4 vp = f.proj * f.view;
  Rect r{1e9f, 1e9f, -1e9f, -1e9f};
  for (int i = 0; i < 256; ++i) {
    const float a = 6.2831853f * static_cast<float>(i) / 256.0f;
    glm::vec2 at;
    if (!to_pixels(vp, f.width, f.height, radius * (std::cos(a) * e1 + std::sin(a) * e2), at))
      continue;
    r = {std::min(r.l, at.x), std::min(r.t, at.y), std::max(r.r, at.x), std::max(r.b, at.y)};
  }
  return r;
}

// A gimbal ring that labels keep off, but its own letter (`owner`, by gimbal_key) and that of the
// ring inside it (`held`: its axle ends on this ring, and its letter there): the circle of `radius`
// about the origin spanned by the unit vectors e1 and e2, in world space (the euler view's three),
// as thick as drawn (`tube`, each side: near lock the locked pair's halo).
struct LabelRing {
  glm::vec3 e1, e2;
  float radius, tube;
  std::string owner, held;
};

// The rings labels keep off: the euler view's three; none in other views.
std::vector<LabelRing> label_rings(const DemoState& s, Mode shown) {
  std::vector<LabelRing> out;
  if (shown != Mode::Euler) return out;
  const bool near = lock_info(s.order, s.angles).near;
  for (int k = 0; k < 3; ++k) {
    const glm::mat3 frame = gimbal_frame(s.order, s.angles, static_cast<Gimbal>(k));
    const glm::vec3 n = glm::normalize(frame * ring_normal(s.order, k));
    const glm::vec3 e1 = glm::normalize(
        glm::cross(n, std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
    // The locked pair's halos near lock, as add_rings draws them (not the lit ring's: a label
    // must not move as the cursor passes).
    const bool halo = near && k != 1;
    out.push_back({e1, glm::cross(n, e1), kRingRadius[k], halo ? kHaloTube : kRingTube,
                   gimbal_key(k), k < 2 ? gimbal_key(k + 1) : std::string()});
  }
  return out;
}

// A ring's outline on screen as `n` segments (from, to), each point where the view projects it.
std::vector<std::pair<glm::vec2, glm::vec2>> ring_segments(const FrameData& f, const LabelRing& r,
                                                           int n = 128) {
  const glm::mat4 vp = f.proj * f.view;
  std::vector<std::pair<glm::vec2, glm::vec2>> out;
  glm::vec2 last(0.0f);
  bool had = false;
  for (int i = 0; i <= n; ++i) {
    const float a = 6.2831853f * static_cast<float>(i) / static_cast<float>(n);
    glm::vec2 at;
    const bool shown =
        to_pixels(vp, f.width, f.height, r.radius * (std::cos(a) * r.e1 + std::sin(a) * r.e2), at);
    if (shown && had) out.push_back({last, at});
    last = at;
    had = shown;
  }
  return out;
}

// Pixels on screen per world unit at the origin, at the scale the view draws the stage.
float px_per_unit(const FrameData& f) {
  return 0.5f * sphere_rect(f.view, f.proj, f.width, f.height, glm::vec3(0.0f), 1.0f).width();
}

// A ring's rectangle on screen: the bounds of its circle's projection, grown by the tube's half
// width on screen (a pixel or two).
Rect ring_rect(const FrameData& f, const LabelRing& ring) {
  return circle_rect(f, ring.radius, ring.e1, ring.e2).inset(-kRingTube * px_per_unit(f));
}

// A disc on screen that labels keep off: the aircraft's, a ghost's.
struct Disc {
  glm::vec2 centre{0.0f};
  float radius = 0.0f;
  // The disc inside a sphere's outline on screen.
  static Disc in(const Rect& r) {
    return {{0.5f * (r.l + r.r), 0.5f * (r.t + r.b)}, 0.5f * std::min(r.width(), r.height())};
  }
  bool meets(const Rect& r) const {
    const glm::vec2 near = glm::clamp(centre, glm::vec2(r.l, r.t), glm::vec2(r.r, r.b));
    return glm::length(near - centre) < radius;
  }
};

// What labels keep off besides one another: the aircraft's disc, the ghosts', the arrows' shafts
// and the gimbal's axles and rings on screen (each but by the label that names it: its
// Label::key()).
struct KeepOff {
  Disc aircraft;
  struct Shaft {
    glm::vec2 a, b;
    std::string owner;
    float half = 0.0f;   // half its width on screen: a ring's tube
    std::string held{};  // a ring's: the key of the ring's letter whose axle ends on it
  };
  std::vector<Shaft> shafts;
  struct Ghost {
    Disc disc;
    std::string owner;
  };
  std::vector<Ghost> ghosts;
  bool meets(const Rect& r, const std::string& key) const {
    if (aircraft.meets(r)) return true;
    if (std::any_of(ghosts.begin(), ghosts.end(),
                    [&](const Ghost& g) { return g.owner != key && g.disc.meets(r); }))
      return true;
    return std::any_of(shafts.begin(), shafts.end(), [&](const Shaft& s) {
      return s.owner != key && s.held != key && segment_meets(r.inset(-s.half), s.a, s.b);
    });
  }
};

// Where a label goes: at its point where that is clear of the labels placed before it (and of
// what `keep` keeps labels off, where given); else moved away from the stage's centre (or turned
// up to 90 degrees from that, or failing those back towards it: a label at the free rectangle's
// edge) by the least distance, in quarter lines, that clears them and stays in the free
// rectangle, with a thin line leading back to its point when its box ends a line's height or
// more from it. False where nothing clears.
bool place_clear(Label& l, const glm::vec4& box, const glm::vec2& centre, const StageRoom& free,
                 const KeepOff* keep, std::vector<Rect>& taken, std::vector<Stroke>& leaders) {
  // Two labels side by side with no space between them read as one word ("Xlost"): a fifth of a
  // line apart at least.
  const float gap = 0.2f * (box.y + box.w);
  // Clear of the labels placed before and of the lines leading to them: a line through a word
  // strikes it out, and reads as the word's own ("lost" through "+Z X" in a front view). (A
  // line placed later may still cross a label placed before it.)
  const auto clear = [&](const Rect& r) {
    if (keep && keep->meets(r, l.key())) return false;
    if (std::any_of(leaders.begin(), leaders.end(), [&](const Stroke& k) {
          return k.points.size() == 2 && segment_meets(r, k.points[0], k.points[1]);
        }))
      return false;
    return std::none_of(taken.begin(), taken.end(),
                        [&](const Rect& t) { return r.inset(-gap).meets(t.inset(0.5f)); });
  };
  const glm::vec2 anchor = l.at;
  if (const Rect r = box_at(anchor, box); clear(r)) {
    taken.push_back(r);
    return true;
  }
  const float line = box.y + box.w;
  glm::vec2 out = anchor - centre;
  out = glm::length(out) > 1.0f ? glm::normalize(out) : glm::vec2(0.0f, -1.0f);
  const auto turned = [&](float deg) {
    const float a = glm::radians(deg), c = std::cos(a), s = std::sin(a);
    return glm::vec2(c * out.x - s * out.y, s * out.x + c * out.y);
  };
  // Far enough to leave the aircraft's disc from its centre, and two lines more.
  const float reach = 2.0f * (keep ? keep->aircraft.radius : 0.0f) + 2.0f * line;
  const int steps = static_cast<int>(std::ceil(reach / (0.25f * line)));
  for (int k = 1; k <= steps; ++k) {
    const float d = 0.25f * line * static_cast<float>(k);
    for (float deg : {0.0f, 30.0f, -30.0f, 60.0f, -60.0f, 90.0f, -90.0f, 135.0f, -135.0f, 180.0f}) {
      const glm::vec2 at = anchor + d * turned(deg);
      const Rect r = box_at(at, box);
      if (!free.holds(r) || !clear(r)) continue;
      // From the point to the box's nearest edge, a little short of both. A line shorter than
      // a line of text is high would read as a mark beside the letters ("_y", "-+Y"): a label
      // that close still reads as its point's.
      const glm::vec2 edge = glm::clamp(anchor, glm::vec2(r.l, r.t), glm::vec2(r.r, r.b));
      std::optional<Stroke> leader;
      if (glm::length(edge - anchor) >= line) {
        const glm::vec2 dir = glm::normalize(edge - anchor);
        leader = Stroke{{anchor + 2.0f * dir, edge - 2.0f * dir},
                        glm::vec4(glm::vec3(l.color), 0.8f),
                        std::max(1.5f, 0.06f * line)};
      }
      l.at = at;
      taken.push_back(r);
      if (leader) leaders.push_back(*leader);
      return true;
    }
  }
  return false;
}

// The labels' places on screen, and every item's rectangle.
class Placer {
 public:
  Placer(FrameData& f, const BodySizes& body, const std::string& prefix)
      : f_(f), body_(body), prefix_(prefix) {}
  void labels(const FontFace& font, const StageRoom& free, float min_em, bool complex_plane,
              const std::vector<LabelShaft>& shafts, const std::vector<LabelRing>& rings,
              const std::vector<Ghost>& ghosts) {
    const glm::mat4 vp = f_.proj * f_.view;
    glm::vec2 centre(0.5f * static_cast<float>(f_.width), 0.5f * static_cast<float>(f_.height));
    to_pixels(vp, f_.width, f_.height, glm::vec3(0.0f), centre);
    std::vector<Rect> taken;
    // The aircraft at the origin (none in the complex plane): the disc its core projects to.
    KeepOff keep;
    if (!complex_plane) keep.aircraft = Disc::in(bounds(glm::vec3(0.0f), body_.core()));
    for (const Ghost& g : ghosts)
      keep.ghosts.push_back({Disc::in(bounds(g.at, kGimbalBody.core())), g.label});
    for (const LabelShaft& sh : shafts) {
      glm::vec2 a, b;
      if (to_pixels(vp, f_.width, f_.height, sh.from, a) &&
          to_pixels(vp, f_.width, f_.height, sh.to, b))
        keep.shafts.push_back({a, b, sh.owner});
    }
    const float scale = px_per_unit(f_);
    for (const LabelRing& ring : rings)
      for (const auto& [a, b] : ring_segments(f_, ring))
        // The tube, and a quarter pixel for the chords inside the circle (128 of them: at
        // 3840x2160 they fall short of it by 0.2 px at most).
        keep.shafts.push_back({a, b, ring.owner, ring.tube * scale + 0.25f, ring.held});
    const KeepOff* craft = complex_plane ? nullptr : &keep;
    // The last added first: a scene's own labels (v, a ghost's, an angle, the lost direction, a
    // ring's letter) keep their places; the world axes' letters, added first, give way.
    for (auto it = f_.labels.rbegin(); it != f_.labels.rend(); ++it) {
      Label& l = *it;
      l.shown = to_pixels(vp, f_.width, f_.height, l.world, l.at);
      if (!l.shown) continue;
      // Clear of the labels and the aircraft; else so at the legible minimum size (a large HUD
      // on a small stage); else a world axis's letter is left out, and any other label is placed
      // clear of the labels alone.
      const glm::vec2 at = l.at;
      if (place_clear(l, label_box(l, font), centre, free, craft, taken, f_.strokes)) continue;
      const float size = l.size_px;
      l.size_px = min_em;
      if (place_clear(l, label_box(l, font), centre, free, craft, taken, f_.strokes)) continue;
      l.size_px = size;
      l.at = at;
      l.shown = !l.text.empty() && l.text.front() != '+' &&
                place_clear(l, label_box(l, font), centre, free, nullptr, taken, f_.strokes);
    }
    for (const Label& l : f_.labels) {
      if (!l.shown) continue;
      add("label " + l.text, box_at(l.at, label_box(l, font)));
    }
  }
  Rect bounds(const glm::vec3& c, float r) const {
    return sphere_rect(f_.view, f_.proj, f_.width, f_.height, c, r);
  }
  void add(const std::string& name, const Rect& q) {
    f_.placed.push_back({prefix_ + name, {q.l, q.t, q.r, q.b}});
  }
  void sphere(const std::string& name, const glm::vec3& c, float r) { add(name, bounds(c, r)); }
  // An arrow from the origin to `tip`: the outline of its two ends, and its head's width.
  void arrow(const std::string& name, const glm::vec3& tip) {
    add(name, bounds(glm::vec3(0.0f), 0.06f).united(bounds(tip, 0.06f)));
  }

 private:
  FrameData& f_;
  BodySizes body_;
  std::string prefix_;
};

void place_items(FrameData& f, const DemoState& s, Mode shown, const FontFace& font,
                 const StageRoom& free, float min_em, const std::string& prefix,
                 float model_reach) {
  const BodySizes body = body_sizes(s, shown);
  Placer p(f, body, prefix);
  const std::vector<LabelRing> rings = label_rings(s, shown);
  p.labels(font, free, min_em, shown == Mode::Complex, label_shafts(s, shown), rings, s.ghosts);
  if (shown == Mode::Complex) {
    // The plane faces the camera: its disc, not the sphere about it.
    p.add("complex plane",
          circle_rect(f, kComplexPlaneRadius, glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)));
    // |z| = 1, in the plane of Re (x) and Im (y): the circle the lecture's unit numbers lie on.
    p.add("unit circle", circle_rect(f, 1.0f, glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)));
    p.sphere("figure", glm::vec3(0.0f),
             model_reach * kFigureSize * static_cast<float>(std::abs(s.z)));
    return;
  }
  p.sphere(
      "aircraft", glm::vec3(0.0f),
      shown == Mode::Euler ? model_reach * body.aircraft : aircraft_reach(s, shown, model_reach));
  if (shown == Mode::Euler) {
    p.sphere("gimbal", glm::vec3(0.0f), kStageRadius);
    for (int k = 0; k < 3; ++k)
      p.add(ring_item_name(static_cast<Gimbal>(k)), ring_rect(f, rings[static_cast<size_t>(k)]));
    const LockInfo lock = lock_info(s.order, s.angles);
    if (lock.near)
      p.add("lost arrow",
            p.bounds(lock.lost * 0.7f, 0.72f).united(p.bounds(-lock.lost * 0.7f, 0.72f)));
  } else {
    // A straight arrow's outline on screen is that of its two ends (and their thickness).
    Rect axes = p.bounds(glm::vec3(0.0f), 0.05f);
    for (Axis a : {Axis::X, Axis::Y, Axis::Z})
      axes = axes.united(p.bounds(body_axis_tip(s, shown, a), 0.05f));
    p.add("body axes", axes);
    if (const std::optional<AngleArc> a = angle_arc(axis_angle_rotation(s, shown), body))
      p.add("rotation axis", p.bounds(a->axis * body.rotation_axis, 0.03f)
                                 .united(p.bounds(-a->axis * body.rotation_axis, 0.03f)));
  }
  for (size_t i = 0; i < s.ghosts.size(); ++i)
    p.sphere("ghost " + std::to_string(i + 1), s.ghosts[i].at, model_reach * kGimbalBody.aircraft);
  if (s.vector) {
    const glm::vec3 v = vector_drawn(*s.vector);
    p.arrow("vector v", v);
    p.arrow("vector v'", s.orientation_quat_in(shown) * v);
  }
}

void add_3d_content(FrameData& f, const DemoState& s, Mode shown) {
  const BodySizes body = body_sizes(s, shown);
  add_world(f, body.world_axes);
  const glm::mat3 orientation = s.orientation_in(shown);
  f.items.push_back({MeshId::Model,
                     glm::mat4(orientation) * glm::scale(glm::mat4(1.0f), glm::vec3(body.aircraft)),
                     glm::vec4(1.0f)});
  if (shown == Mode::Euler) {
    add_rings(f, s);
  } else {
    add_body_axes(f, orientation, body.body_axes,
                  shown == Mode::Matrix && !is_rotation(s.matrix.r()));
    add_axis_angle(f, axis_angle_rotation(s, shown), body);
  }
  add_ghosts(f, s);
  const bool euler = shown == Mode::Euler;
  // The trails follow the nose of the aircraft at the gimbal's size: here, of the one drawn.
  const auto nose = [&](std::vector<glm::vec3> pts) {
    for (glm::vec3& p : pts) p *= body.aircraft / kGimbalBody.aircraft;
    return pts;
  };
  add_trail(f, nose(euler ? s.trail_stack : s.trail_model),
            euler ? palette::kTrailStack : palette::kTrailModel, 0.016f);
  // Each half of a split view shows the other half's path too, thinner and dimmer.
  if (s.mode == Mode::Split)
    add_trail(f, nose(euler ? s.trail_model : s.trail_stack),
              dim(euler ? palette::kTrailModel : palette::kTrailStack, 0.7f), 0.008f);
  if (s.vector) add_vector(f, *s.vector, s.orientation_quat_in(shown));
  if (s.drag && !s.drag->ring && s.drag->mode == shown) add_drag_arc(f, *s.drag);
}

}  // namespace

std::vector<LabelShaft> label_shafts(const DemoState& s, Mode shown) {
  std::vector<LabelShaft> out;
  if (shown == Mode::Complex) return out;
  if (shown == Mode::Euler)
    // Each ring's axle, from the ring out to the one (or the stand) that holds it, both ways.
    for (int k = 0; k < 3; ++k) {
      const glm::mat3 frame = gimbal_frame(s.order, s.angles, static_cast<Gimbal>(k));
      const glm::vec3 axis = frame * axis_vector(s.order.axes[static_cast<size_t>(k)]);
      const float outer = k == 0 ? kStandRadius : kRingRadius[k - 1];
      for (float side : {1.0f, -1.0f})
        out.push_back({side * kRingRadius[k] * axis, side * outer * axis, gimbal_key(k)});
    }
  if (shown == Mode::Quaternion || shown == Mode::Matrix) {
    for (Axis a : {Axis::X, Axis::Y, Axis::Z})
      out.push_back({glm::vec3(0.0f), body_axis_tip(s, shown, a), body_axis_letter(a)});
    // The rotation's axis, each way (yellow, its arrowhead at the positive end): no label names it.
    const BodySizes body = body_sizes(s, shown);
    if (const std::optional<AngleArc> a = angle_arc(axis_angle_rotation(s, shown), body))
      out.push_back({-a->axis * body.rotation_axis, a->axis * body.rotation_axis, ""});
  }
  if (s.vector) {
    const glm::vec3 v = vector_drawn(*s.vector);
    out.push_back({glm::vec3(0.0f), v, "v"});
    out.push_back({glm::vec3(0.0f), s.orientation_quat_in(shown) * v, "v'"});
  }
  return out;
}

glm::mat4 camera_view(const Camera& c, double distance) {
  const glm::vec3 eye(distance * eye_direction(c));
  return glm::lookAt(eye, glm::vec3(0.0f), glm::vec3(0, 1, 0));
}

void add_stage(FrameData& f, const DemoState& s, Mode shown, const FontFace& font, float label_em,
               float min_em, const StageRoom& room, const std::string& prefix, float model_reach) {
  const Rect free = room.largest();
  // The complex plane is seen from the front, whatever the orbit camera does.
  const bool plane = shown == Mode::Complex;
  const Camera camera = plane ? Camera{0.0, 0.0, kStageFramingDistance} : s.camera;
  float radius = kStageRadius;
  if (plane) {
    add_complex_plane(f, s.z);
    radius = kComplexPlaneRadius;
  } else {
    add_3d_content(f, s, shown);
    // A quaternion or matrix view keeps what it draws (keep_list), every label with its box.
    if (shown != Mode::Euler) radius = 0.0f;
    if (shown == Mode::Euler && s.vector) radius = std::max(radius, kVectorDrawn + 0.05f);
  }
  // Labels at their size, or at the smallest legible one where that does not fit (a long ghost
  // label at a large HUD size on a small screen).
  const glm::mat4 framing = camera_view(camera, kStageFramingDistance);
  bool fits = false;
  for (float size : {label_em, min_em}) {
    for (Label& l : f.labels) l.size_px = size;
    f.proj = framed_projection(framing, kStageFovDeg, f.width, f.height, free,
                               keep_list(f, s, shown, font, radius, model_reach), &fits);
    if (fits) break;
  }
  // The complex plane around the panels where that draws it larger (by kLayoutGain): with z far
  // out, its arrow may run on under a panel's edge (the HUD on a 5:4 screen). Not the 3D views:
  // what they keep turns with the orientation, and the stage would jump from one side of a panel
  // to the other as a key turns it.
  StageRoom labels{free, {}};
  if (fits && plane)
    if (const std::optional<glm::mat4> p =
            framed_around(framing, kStageFovDeg, f.width, f.height, room,
                          keep_list(f, s, shown, font, radius, model_reach, true),
                          framing_scale(f.proj, f.width), kLayoutGain)) {
      f.proj = *p;
      labels = room;
    }
  f.view = camera_view(camera, camera.distance);
  place_items(f, s, shown, font, labels, min_em, prefix, model_reach);
}

}  // namespace gd
