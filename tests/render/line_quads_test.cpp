// Lines wider than core GL's one pixel are quads made on screen (render/line_quads.h).
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "render/line_quads.h"

namespace gd {
namespace {

TEST(Lines, OnePixelUpToFullHdTwoAtFourK) {
  EXPECT_EQ(line_width_px(360), 1.0f);
  EXPECT_EQ(line_width_px(1080), 1.0f);
  EXPECT_EQ(line_width_px(2160), 2.0f);
  EXPECT_EQ(line_width_px(4320), 4.0f);
}

// Pixels of a device-coordinate point in a width x height viewport.
glm::vec2 pixel(const glm::vec3& ndc, int w, int h) {
  return {(ndc.x + 1.0f) * 0.5f * static_cast<float>(w),
          (ndc.y + 1.0f) * 0.5f * static_cast<float>(h)};
}

TEST(Lines, AQuadIsTheSegmentWidenedByTheWidthAcrossItOnScreen) {
  const int w = 3840, h = 2160;
  const glm::mat4 vp =
      glm::perspective(glm::radians(40.0f), static_cast<float>(w) / h, 0.1f, 50.0f) *
      glm::lookAt(glm::vec3(2, 1.5f, 6), glm::vec3(0), glm::vec3(0, 1, 0));
  const std::vector<LineVertex> seg = {{{-1.7f, 0, 0}, glm::vec4(1)},
                                       {{1.7f, 0.3f, -0.5f}, glm::vec4(1)}};
  const std::vector<glm::vec3> q = line_quads(seg, vp, w, h, 2.0f);
  ASSERT_EQ(q.size(), 6u);
  // The ends as projected, and the quad's corners either side of them by 1 px across.
  const auto end = [&](const glm::vec3& p) {
    const glm::vec4 c = vp * glm::vec4(p, 1.0f);
    return glm::vec3(c) / c.w;
  };
  const glm::vec3 a = end(seg[0].position), b = end(seg[1].position);
  const glm::vec2 pa = pixel(a, w, h), pb = pixel(b, w, h);
  const glm::vec2 along = glm::normalize(pb - pa);
  for (const glm::vec3& corner : q) {
    const glm::vec3 from = glm::length(corner - a) < glm::length(corner - b) ? a : b;
    const glm::vec2 d = pixel(corner, w, h) - pixel(from, w, h);
    EXPECT_NEAR(glm::length(d), 1.0f, 1e-2f);      // half the width
    EXPECT_NEAR(glm::dot(d, along), 0.0f, 1e-2f);  // across the segment
    EXPECT_NEAR(corner.z, from.z, 1e-6f);          // at the end's depth
  }
}

TEST(Lines, ASegmentBehindTheCameraIsLeftOut) {
  const glm::mat4 vp = glm::perspective(glm::radians(40.0f), 1.0f, 0.1f, 50.0f) *
                       glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
  const std::vector<LineVertex> lines = {{{0, 0, 0}, glm::vec4(1)},
                                         {{0, 0, 10}, glm::vec4(1)},
                                         {{0, 0, 0}, glm::vec4(1)},
                                         {{1, 0, 0}, glm::vec4(1)}};
  EXPECT_EQ(line_quads(lines, vp, 100, 100, 2.0f).size(), 6u);
}

}  // namespace
}  // namespace gd
