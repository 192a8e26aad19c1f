// Generated shapes, no GL: the trail tube.
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "render/shapes.h"

namespace gd {
namespace {

TEST(Tube, RingsAroundEachDistinctPoint) {
  const std::vector<glm::vec3> path = {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  const Primitive p = make_tube(path, 0.1f, 8);
  ASSERT_EQ(p.vertices.size(), 3u * 8u);  // the repeated point is skipped
  EXPECT_EQ(p.indices.size(), 2u * 8u * 6u);
  const glm::vec3 centres[] = {path[0], path[1], path[3]};
  for (size_t i = 0; i < p.vertices.size(); ++i) {
    const glm::vec3 centre = centres[i / 8];
    const Vertex& v = p.vertices[i];
    EXPECT_NEAR(glm::distance(v.position, centre), 0.1f, 1e-5f) << i;
    EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f) << i;
    // Normals point away from the path.
    EXPECT_NEAR(glm::dot(v.normal, (v.position - centre) / 0.1f), 1.0f, 1e-4f) << i;
  }
  for (std::uint32_t i : p.indices) EXPECT_LT(i, p.vertices.size());
}

TEST(Tube, OutsideFacesAreCounterClockwise) {
  // The mesh shader lights the front face with the normal and the back face with its opposite.
  const Primitive p = make_tube({{0, 0, 0}, {0, 0, 1}}, 0.5f, 12);
  for (size_t t = 0; t < p.indices.size(); t += 3) {
    const Vertex& a = p.vertices[p.indices[t]];
    const Vertex& b = p.vertices[p.indices[t + 1]];
    const Vertex& c = p.vertices[p.indices[t + 2]];
    const glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
    EXPECT_GT(glm::dot(face, a.normal + b.normal + c.normal), 0.0f) << "triangle " << t / 3;
  }
}

TEST(Tube, NoTwistAlongAStraightPath) {
  std::vector<glm::vec3> path;
  for (int i = 0; i < 50; ++i) path.push_back({0.0f, 0.0f, 0.1f * static_cast<float>(i)});
  const Primitive p = make_tube(path, 0.2f, 6);
  for (size_t ring = 1; ring < path.size(); ++ring)
    EXPECT_NEAR(glm::dot(p.vertices[ring * 6].normal, p.vertices[0].normal), 1.0f, 1e-5f) << ring;
}

TEST(Tube, FewerThanTwoDistinctPointsIsEmpty) {
  EXPECT_TRUE(make_tube({}, 0.1f, 8).vertices.empty());
  EXPECT_TRUE(make_tube({{1, 2, 3}, {1, 2, 3}}, 0.1f, 8).indices.empty());
}

}  // namespace
}  // namespace gd
