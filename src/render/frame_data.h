// One frame as plain data: what to draw, where, in which colour. Built from the demo state by
// app/frame_builder; the renderer only reads it. No GL types here.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace gd {

// Gimbal ring geometry. The model is scaled to a largest extent of 1, so an inner radius of 0.82
// clears a typical aircraft in any orientation; each outer ring is a little larger.
constexpr float kRingRadius[3] = {1.12f, 0.97f, 0.82f};  // outer, middle, inner
constexpr float kRingTube = 0.027f;
constexpr float kHaloTube = 0.055f;  // the lock highlight around a ring

// Meshes the renderer owns. The model is the loaded glTF; the rest are generated shapes.
enum class MeshId {
  Model,
  RingOuter,
  RingMiddle,
  RingInner,  // tori of the three gimbal radii
  HaloOuter,
  HaloMiddle,
  HaloInner,  // fatter tori drawn behind a ring to highlight it
  Cylinder,   // radius 1, along +Y from 0 to 1
  Cone,       // base radius 1 at y=0, tip at y=1
  Sphere,     // radius 1
  Count
};

struct DrawItem {
  MeshId mesh = MeshId::Model;
  glm::mat4 model{1.0f};
  glm::vec4 color{1.0f};  // multiplies the mesh's own colour (white for shapes)
};

// A path drawn as one tube (the nose trails): one draw call however long the path is, where
// a rod and a ball for each segment made thousands of small draws a frame.
struct Tube {
  std::vector<glm::vec3> points;  // world
  float radius = 0.01f;
  glm::vec4 color{1.0f};
};

struct LineVertex {
  glm::vec3 position;
  glm::vec4 color;
};

// A block of HUD text lines with a panel behind it. Each line may set its own colour.
struct HudLine {
  std::string text;  // UTF-8; Latin-1 characters are drawn
  glm::vec4 color{1.0f};
};
// Fixed: the builder sets `rect` itself (a plot's labels); the others are placed from the anchor.
enum class Anchor { TopLeft, TopRight, BottomLeft, BottomRight, BottomCentre, Centre, Fixed };
struct HudBlock {
  Anchor anchor = Anchor::TopLeft;
  float size_px = 24.0f;  // font em size in pixels
  std::vector<HudLine> lines;
  glm::vec4 panel{0.0f, 0.0f, 0.0f, 0.55f};
  glm::vec2 offset{0.0f};  // pixels (y down) added to the anchored position
  // Where the panel goes: left, top, right, bottom in pixels from the viewport's top left,
  // placed by the frame builder from the anchor, the offset and the font's metrics.
  glm::vec4 rect{0.0f};
  // The layout panel the block belongs to ("hud", "caption", "plot"...): its text lines are
  // listed under that name by `--print-layout`.
  std::string layout_name;
};

// Text anchored to a point in the world (axis letters), drawn on top of the scene. The frame
// builder projects the anchor: the text is centred on `at` (pixels from the viewport's top left),
// its baseline 0.35 em below it.
struct Label {
  glm::vec3 world;
  std::string text;
  glm::vec4 color{1.0f};
  float size_px = 20.0f;
  glm::vec2 at{0.0f};
  bool shown = false;  // false: behind the camera
  // What it names where its text is not unique (a proper Euler order's two rings share a letter):
  // "gimbal 0" .. "gimbal 2" for a ring's letter; empty: its text.
  std::string names{};
  const std::string& key() const { return names.empty() ? text : names; }
};

// A polyline in pixels (origin top left of the viewport), drawn over the scene with the HUD: plot
// curves, axes and panels' frames. `dash` > 0 draws dashes of that many pixels with gaps as long.
struct Stroke {
  std::vector<glm::vec2> points;
  glm::vec4 color{1.0f};
  float width = 2.0f;
  float dash = 0.0f;
};

// A filled rectangle in pixels (left, top, right, bottom), drawn before the strokes: a plot's
// background. Fills and strokes go over the scene and its labels and under the HUD blocks.
struct Fill {
  glm::vec4 rect{0.0f};
  glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};
};

// A named rectangle of the layout (app/screen/layout.h): left, top, right, bottom in pixels from
// the viewport's top left.
struct NamedRect {
  std::string name;
  glm::vec4 rect{0.0f};
};

// One drawn line of text and where it is: a HUD block's line (panel: the block's panel) or a
// label in the 3D view (panel: "view", in split view "view euler" / "view quaternion").
struct TextItem {
  std::string panel, text;  // text exactly as drawn, UTF-8
  glm::vec4 rect{0.0f};
};

struct FrameData {
  // Viewport in the bound framebuffer, GL pixels from the bottom left. A split view draws two
  // FrameData side by side; HUD and label positions are relative to the viewport.
  int x = 0;
  int y = 0;
  int width = 1280;
  int height = 720;
  glm::vec4 clear{0.11f, 0.12f, 0.15f, 1.0f};
  bool clear_first = true;  // false: draw over what is there (an overlay across a split view)
  glm::mat4 view{1.0f};
  glm::mat4 proj{1.0f};
  glm::vec3 light_dir{0.4f, 0.8f, 0.45f};  // towards the light, world space
  std::vector<DrawItem> items;
  std::vector<Tube> tubes;
  std::vector<LineVertex> lines;  // GL_LINES pairs: grid and world axes
  std::vector<Label> labels;
  std::vector<HudBlock> hud;
  std::vector<Fill> fills;
  std::vector<Stroke> strokes;
  // Where the builder put things, for `--print-layout` and the layout test: the panels and the
  // things that teach, `placed` (gimbal, aircraft, labels, ghosts, the lost-direction arrow).
  std::vector<NamedRect> panels, placed;
  std::vector<TextItem> texts;  // every drawn line of text (app/screen/layout.h: text_items)
};

}  // namespace gd
