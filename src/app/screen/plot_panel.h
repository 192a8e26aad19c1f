// The strip chart panel (`plot angles|rates|speed`): the last kPlotSeconds of the history
// (app/state/plot_history.h) as lines in pixels, with its axes, labels, legend and the near-lock
// band. Each line has its gimbal's axis colour and its own dash pattern (solid outer, dashed
// middle, dotted inner), so it reads without colour too; a wrap-around at +-180 degrees is a break,
// not a vertical line. Pure: FrameData fills, strokes and fixed-place text blocks.
#pragma once

#include <vector>

#include "app/state/state.h"
#include "render/frame_data.h"
#include "text/font_face.h"

namespace gd {

struct PlotPanel {
  glm::vec4 rect{0.0f};  // the panel: left, top, right, bottom in the frame's pixels
  std::vector<Fill> fills;
  std::vector<Stroke> strokes;
  std::vector<HudBlock> text;  // Anchor::Fixed, each inside `rect`
};

// Whether the plot shows: one is chosen, the HUD is on and the help overlay is not.
bool plot_shown(const DemoState& s);

// How tall the chart may be: its share of the frame's height, and the whole panel's of the height
// above its bottom.
struct PlotShares {
  float chart = 0.18f, most = 0.36f;
};
// A strip across the window, under the stage; a panel in a corner beside the stage is taller;
// under split view's right half, shorter (the aircraft above it has only that half's width).
constexpr PlotShares kPlotStrip{}, kPlotBeside{0.3f, 0.6f}, kPlotHalf{0.12f, 0.36f};

// The panel across a frame of width x height, from `margin` to the right edge less it, its
// bottom at `bottom` (pixels from the top: above the caption). Its text is at `em`, or smaller
// down to `min_em` where the panel would otherwise take more than `shares.most` of the height
// above `bottom` or its legend would not fit.
PlotPanel plot_panel(const DemoState& s, const FontFace& font, float em, float min_em, int width,
                     int height, float margin, float bottom, const PlotShares& shares = kPlotStrip);

}  // namespace gd
