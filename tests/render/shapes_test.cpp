// Back-face culling draws only the side a triangle's counter-clockwise winding calls its front. So
// every generated shape must be closed (no hole to look through at a culled inside) and wind
// outward (its vertex normals, which point out, agree with each triangle's face normal), and so
// must the bundled aircraft, whose material is single-sided.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <tuple>

#include "asset/gltf_loader.h"
#include "render/frame_data.h"
#include "render/shapes.h"

namespace gd {
namespace {

glm::vec3 face_cross(const Primitive& p, std::size_t t) {
  const glm::vec3 a = p.vertices[p.indices[t]].position, b = p.vertices[p.indices[t + 1]].position,
                  c = p.vertices[p.indices[t + 2]].position;
  return glm::cross(b - a, c - a);
}

// Triangles whose face normal disagrees with the normals of their corners (degenerate ones, of
// zero or rounding-error area as at a sphere's poles, have no direction and are not counted).
int inward_triangles(const Primitive& p) {
  int bad = 0;
  for (std::size_t t = 0; t + 2 < p.indices.size(); t += 3) {
    const glm::vec3 n = face_cross(p, t);
    if (glm::length(n) < 1e-6f) continue;
    for (int k = 0; k < 3; ++k)
      if (glm::dot(n, p.vertices[p.indices[t + k]].normal) <= 0.0f) {
        ++bad;
        break;
      }
  }
  return bad;
}

// Directed edges (positions welded on a fine grid) that no triangle crosses the other way.
int open_edges(const Primitive& p) {
  using Key = std::tuple<long, long, long>;
  const auto key = [&](std::uint32_t i) {
    const glm::vec3 v = p.vertices[i].position * 65536.0f;
    return Key{std::lround(v.x), std::lround(v.y), std::lround(v.z)};
  };
  std::map<std::pair<Key, Key>, int> edges;
  for (std::size_t t = 0; t + 2 < p.indices.size(); t += 3) {
    if (glm::length(face_cross(p, t)) < 1e-6f) continue;
    for (int k = 0; k < 3; ++k) {
      const Key a = key(p.indices[t + k]), b = key(p.indices[t + (k + 1) % 3]);
      if (a != b) ++edges[{a, b}];
    }
  }
  int open = 0;
  for (const auto& [e, n] : edges) {
    const auto back = edges.find({e.second, e.first});
    if (back == edges.end() || back->second != n) ++open;
  }
  return open;
}

TEST(Shapes, EveryShapeIsClosedAndWindsOutward) {
  const std::pair<std::string, Primitive> shapes[] = {
      {"torus", make_torus(kRingRadius[0], kRingTube, 128, 12)},
      {"halo torus", make_torus(kRingRadius[2], kHaloTube, 128, 12)},
      {"coarse torus", make_torus(1.0f, 0.25f, 7, 3)},
      {"cylinder", make_cylinder(16)},
      {"cone", make_cone(24)},
      {"sphere", make_sphere(10, 16)},
  };
  for (const auto& [name, p] : shapes) {
    ASSERT_FALSE(p.indices.empty()) << name;
    EXPECT_EQ(inward_triangles(p), 0) << name;
    EXPECT_EQ(open_edges(p), 0) << name;
  }
}

TEST(Winding, TheAircraftWindsWithItsNormals) {
  const Model m = load_model(GIMBAL_ASSET_DIR "/aircraft.glb");
  std::size_t triangles = 0;
  for (const Primitive& p : m.primitives) {
    EXPECT_FALSE(p.double_sided);
    EXPECT_FALSE(p.flat_normals);
    EXPECT_EQ(inward_triangles(p), 0);
    triangles += p.indices.size() / 3;
  }
  EXPECT_EQ(triangles, 528u);  // the whole aircraft was checked (make_aircraft prints the count)
}

// The trail tube (open at its ends; drawn with culling off).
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
