#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "render/frame_data.h"

namespace gd {

// The width in pixels the frame's lines (grid, world axes, angle arcs) are drawn at: one pixel up
// to 1619 rows, then growing with the height (2 at 3840x2160), so that they stay as visible on a
// large screen as on a projector.
float line_width_px(int frame_height);

// The segment a-b as a quad `width_px` wide on screen: two triangles into `out`, in normalised
// device coordinates (x, y, z after the divide by w), for a view-projection of identity. False
// (nothing written) where an end is behind the camera or the segment has no length on screen.
bool segment_quad(const glm::vec3& a, const glm::vec3& b, const glm::mat4& view_proj, int width,
                  int height, float width_px, glm::vec3 out[6]);

// Segments (pairs of `lines`, as GL_LINES takes them) as quads `width_px` wide on screen: two
// triangles a segment, in normalised device coordinates (x, y, z after the divide by w), for a
// view-projection of identity. A segment with an end behind the camera is left out.
std::vector<glm::vec3> line_quads(const std::vector<LineVertex>& lines, const glm::mat4& view_proj,
                                  int width, int height, float width_px);

}  // namespace gd
