// What the loader does with valid files: transforms and their order, quaternion components,
// mirrored winding, strips and fans, skipped points, index and attribute formats, given and
// computed normals, scene choice, GLB.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>

#include "asset/gltf_loader.h"
#include "asset_test_support.h"

namespace gd::test {
namespace {

// Tetrahedron corners (vertex i of a loaded tetrahedron is corner i: every corner is used, and
// vertices stay shared and in accessor order, flat or not), and the corners of the base model's
// triangles.
const glm::vec3 kCorner[4] = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const int kTetraIndex[12] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};

gd::Model load_json(const Json& j) {
  const Bytes b = to_bytes(j.dump());
  return gd::load_model_from_memory(b.data(), b.size(), "test.gltf", "");
}

// Appends `bytes` to buffer 0 (re-encoding its data URI) as a new bufferView; returns its index.
int add_view(Json& j, Bytes& bin, const Bytes& bytes) {
  while (bin.size() % 4 != 0) bin.push_back(0);
  const std::size_t offset = bin.size();
  bin.insert(bin.end(), bytes.begin(), bytes.end());
  j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes.size()}});
  j["buffers"][0] = {{"byteLength", bin.size()}, {"uri", data_uri(bin)}};
  return static_cast<int>(j["bufferViews"].size() - 1);
}

template <typename T>
Bytes raw(const std::vector<T>& v) {
  Bytes b(v.size() * sizeof(T));
  std::memcpy(b.data(), v.data(), b.size());
  return b;
}

int add_accessor(Json& j, int view, int component_type, int count, const char* type,
                 bool normalized = false) {
  Json a = {
      {"bufferView", view}, {"componentType", component_type}, {"count", count}, {"type", type}};
  if (normalized) a["normalized"] = true;
  j["accessors"].push_back(a);
  return static_cast<int>(j["accessors"].size() - 1);
}

glm::vec3 face_normal(const gd::Primitive& p, std::size_t t) {
  const glm::vec3 a = p.vertices[p.indices[t]].position, b = p.vertices[p.indices[t + 1]].position,
                  c = p.vertices[p.indices[t + 2]].position;
  return glm::normalize(glm::cross(b - a, c - a));
}

// Outward: each triangle winds counter-clockwise seen from outside, so its face normal (what a flat
// primitive is shaded with, and what back-face culling keeps) points away from the centroid.
void expect_outward(const gd::Primitive& p) {
  glm::vec3 centroid(0.0f);
  for (const gd::Vertex& v : p.vertices)
    centroid += v.position / static_cast<float>(p.vertices.size());
  for (std::size_t t = 0; t < p.indices.size(); t += 3) {
    const gd::Vertex& a = p.vertices[p.indices[t]];
    const glm::vec3 mid = (a.position + p.vertices[p.indices[t + 1]].position +
                           p.vertices[p.indices[t + 2]].position) /
                          3.0f;
    EXPECT_GT(glm::dot(face_normal(p, t), mid - centroid), 0.0f) << "triangle " << t / 3;
  }
}

TEST(Behaviour, WithoutNormalsTheBaseModelIsFlatWithSharedVerticesAndOutwardFaces) {
  const gd::Model m = load_json(tetra_json());
  ASSERT_EQ(m.primitives.size(), 1u);
  EXPECT_TRUE(m.primitives[0].flat_normals);
  EXPECT_FALSE(m.primitives[0].double_sided);
  EXPECT_EQ(m.primitives[0].vertices.size(), 4u);  // no copy per triangle corner
  expect_outward(m.primitives[0]);
  EXPECT_EQ(check_model_invariants(m), "");
  // Extent 2 along x becomes 1: corner 1 - corner 0 = (1, 0, 0).
  const auto& v = m.primitives[0].vertices;
  EXPECT_NEAR(glm::length(v[1].position - v[0].position - glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
}

TEST(Behaviour, DoubleSidedComesFromTheMaterial) {
  Json j = tetra_json();
  j["materials"] = {{{"doubleSided", true}}};
  j["meshes"][0]["primitives"][0]["material"] = 0;
  EXPECT_TRUE(load_json(j).primitives[0].double_sided);
}

TEST(Behaviour, QuaternionIsXyzwInTheFile) {
  Json j = tetra_json();
  const double h = std::sqrt(0.5);
  j["nodes"][0]["rotation"] = {0.0, 0.0, h, h};  // [x, y, z, w]: 90 degrees about +Z
  const gd::Model m = load_json(j);
  const auto& v = m.primitives[0].vertices;
  // Corner 1 (2, 0, 0) turns to (0, 2, 0): it is now 1 above corner 0 (extent 2 along y).
  const glm::vec3 d = v[1].position - v[0].position;
  EXPECT_NEAR(d.x, 0.0f, 1e-6f);
  EXPECT_NEAR(d.y, 1.0f, 1e-6f);
  EXPECT_NEAR(d.z, 0.0f, 1e-6f);
  expect_outward(m.primitives[0]);
}

TEST(Behaviour, ParentTimesChildTimesTranslateRotateScale) {
  // Node 0 draws the mesh untransformed; node 1 (translation 10 in x) has child node 2 (rotation 90
  // about Z, scale 2) that draws it again. World of the copy = T(10,0,0) * R * S.
  Json j = tetra_json();
  const double h = std::sqrt(0.5);
  j["nodes"] = {{{"mesh", 0}},
                {{"translation", {10, 0, 0}}, {"children", {2}}},
                {{"rotation", {0.0, 0.0, h, h}}, {"scale", {2, 2, 2}}, {"mesh", 0}}};
  j["scenes"][0]["nodes"] = {0, 1};
  const gd::Model m = load_json(j);
  ASSERT_EQ(m.primitives.size(), 2u);
  const auto& a = m.primitives[0].vertices;
  const auto& b = m.primitives[1].vertices;
  ASSERT_EQ(a.size(), 4u);
  ASSERT_EQ(b.size(), 4u);
  const float scale =
      glm::length(a[1].position - a[0].position) / 2.0f;  // file units -> output units
  const glm::dquat q(h, 0.0, 0.0, h);
  for (std::size_t k = 0; k < 4; ++k) {
    const glm::dvec3 p(kCorner[k]);
    const glm::dvec3 world = glm::dvec3(10, 0, 0) + q * (2.0 * p);
    const glm::vec3 expected = a[k].position + scale * glm::vec3(world - p);
    EXPECT_NEAR(glm::length(b[k].position - expected), 0.0f, 1e-5f) << k;
  }
}

TEST(Behaviour, MirrorKeepsFrontFacesOutward) {
  Json j = tetra_json();
  j["nodes"][0]["scale"] = {-1, 1, 1};
  const gd::Model m = load_json(j);
  expect_outward(m.primitives[0]);
  // And given normals are mirrored with the surface.
  Json k = tetra_json();
  Bytes bin = tetra_bin();
  std::vector<float> normals;
  for (const glm::vec3& c : kCorner) {
    const glm::vec3 n = glm::normalize(c - glm::vec3(0.5f, 0.25f, 0.25f));
    normals.insert(normals.end(), {n.x, n.y, n.z});
  }
  const int view = add_view(k, bin, raw(normals));
  k["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = add_accessor(k, view, 5126, 4, "VEC3");
  k["nodes"][0]["scale"] = {-1, 1, 1};
  const gd::Model g = load_json(k);
  const gd::Primitive& p = g.primitives[0];
  ASSERT_EQ(p.vertices.size(), 4u);  // given normals: vertices stay shared
  EXPECT_LT(p.vertices[1].normal.x,
            0.0f);  // corner (2,0,0) is now on the -x side, normal points -x
}

TEST(Behaviour, NormalsUseTheInverseTranspose) {
  Json j = tetra_json();
  Bytes bin = tetra_bin();
  const float s = std::sqrt(0.5f);
  const std::vector<float> normals = {s, s, 0, s, s, 0, s, s, 0, s, s, 0};
  const int view = add_view(j, bin, raw(normals));
  j["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = add_accessor(j, view, 5126, 4, "VEC3");
  j["nodes"][0]["scale"] = {4, 1, 1};
  const gd::Model m = load_json(j);
  // inverse transpose of diag(4,1,1) is diag(1/4,1,1): (1,1,0) -> (1/4,1,0), normalised.
  const glm::vec3 expected = glm::normalize(glm::vec3(0.25f, 1.0f, 0.0f));
  for (const gd::Vertex& v : m.primitives[0].vertices) {
    EXPECT_NEAR(glm::length(v.normal - expected), 0.0f, 1e-6f);
  }
}

TEST(Behaviour, ZeroNormalsAreReplaced) {
  Json j = tetra_json();
  Bytes bin = tetra_bin();
  const int view = add_view(j, bin, raw(std::vector<float>(12, 0.0f)));
  j["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = add_accessor(j, view, 5126, 4, "VEC3");
  const gd::Model m = load_json(j);
  EXPECT_EQ(check_model_invariants(m), "");
}

TEST(Behaviour, StripFanAndSkippedPoints) {
  // A unit square as a 4-vertex strip and as a 4-vertex fan, plus a POINTS primitive that is
  // skipped.
  Json j = tetra_json();
  Bytes bin = tetra_bin();
  const std::vector<float> strip = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  const std::vector<float> fan = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  const int sa = add_accessor(j, add_view(j, bin, raw(strip)), 5126, 4, "VEC3");
  const int fa = add_accessor(j, add_view(j, bin, raw(fan)), 5126, 4, "VEC3");
  j["meshes"][0]["primitives"] = {{{"attributes", {{"POSITION", sa}}}, {"mode", 5}},
                                  {{"attributes", {{"POSITION", 0}}}, {"mode", 0}},
                                  {{"attributes", {{"POSITION", fa}}}, {"mode", 6}},
                                  {{"attributes", {{"POSITION", 0}}}, {"indices", 1}, {"mode", 1}}};
  const gd::Model m = load_json(j);
  ASSERT_EQ(m.primitives.size(), 2u);
  for (const gd::Primitive& p : m.primitives) {
    EXPECT_EQ(p.indices.size(), 6u);
    EXPECT_TRUE(p.flat_normals);
    for (std::size_t t = 0; t < p.indices.size(); t += 3)  // both faces +z
      EXPECT_NEAR(face_normal(p, t).z, 1.0f, 1e-6f);
  }
}

TEST(Behaviour, IndexFormats) {
  for (int type : {5121, 5123, 5125}) {
    Json j = tetra_json();
    Bytes bin = tetra_bin();
    Bytes idx;
    for (int i : kTetraIndex) {
      if (type == 5121) idx.push_back(static_cast<unsigned char>(i));
      if (type == 5123) {
        const Bytes b = raw(std::vector<std::uint16_t>{static_cast<std::uint16_t>(i)});
        idx.insert(idx.end(), b.begin(), b.end());
      }
      if (type == 5125) {
        const Bytes b = raw(std::vector<std::uint32_t>{static_cast<std::uint32_t>(i)});
        idx.insert(idx.end(), b.begin(), b.end());
      }
    }
    j["meshes"][0]["primitives"][0]["indices"] =
        add_accessor(j, add_view(j, bin, idx), type, 12, "SCALAR");
    const gd::Model m = load_json(j);
    EXPECT_EQ(triangle_total(m), 4u) << type;
    expect_outward(m.primitives[0]);
  }
}

TEST(Behaviour, ColourAndTexcoordFormats) {
  Json j = tetra_textured_json(data_uri(tetra_uv_bin()),
                               "data:image/png;base64," + base64(make_png(2, 2, 4)));
  Bytes bin = tetra_uv_bin();
  // COLOR_0 as normalized UNSIGNED_SHORT VEC4, TEXCOORD_0 as normalized UNSIGNED_BYTE VEC2 (padded
  // to 4).
  const std::vector<std::uint16_t> colour = {65535, 0, 0,     65535, 0,     65535, 0,     32768,
                                             0,     0, 65535, 0,     65535, 65535, 65535, 65535};
  const Bytes uv = {0, 0, 0, 0, 255, 0, 0, 0, 0, 255, 0, 0, 255, 255, 0, 0};
  const int cv = add_view(j, bin, raw(colour));
  const int tv = add_view(j, bin, uv);
  j["bufferViews"][tv]["byteStride"] = 4;
  j["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] =
      add_accessor(j, cv, 5123, 4, "VEC4", true);
  j["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] =
      add_accessor(j, tv, 5121, 4, "VEC2", true);
  const gd::Model m = load_json(j);
  ASSERT_EQ(m.primitives.size(), 1u);
  ASSERT_EQ(m.images.size(), 1u);
  const auto& v = m.primitives[0].vertices;
  // Vertex i is corner i.
  EXPECT_EQ(v[0].color, glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(v[2].color, glm::vec4(0, 0, 1, 0));
  EXPECT_NEAR(v[1].color.a, 32768.0f / 65535.0f, 1e-6f);
  EXPECT_EQ(v[2].uv, glm::vec2(0, 1));
  EXPECT_EQ(v[1].uv, glm::vec2(1, 0));
  EXPECT_EQ(m.primitives[0].base_color, glm::vec4(0.5f, 1.0f, 1.0f, 1.0f));
}

TEST(Behaviour, BaseColourFactorIsClampedToTheUnitRange) {
  Json j = tetra_json();
  j["materials"] = {{{"pbrMetallicRoughness", {{"baseColorFactor", {2.0, -1.0, 0.5, 1e300}}}}}};
  j["meshes"][0]["primitives"][0]["material"] = 0;
  EXPECT_EQ(load_json(j).primitives[0].base_color, glm::vec4(1.0f, 0.0f, 0.5f, 1.0f));
}

TEST(Behaviour, ColourWithoutNormalizedFlagIsRefused) {
  Json j = tetra_json();
  Bytes bin = tetra_bin();
  const int cv = add_view(j, bin, Bytes(16, 200));
  j["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = add_accessor(j, cv, 5121, 4, "VEC4");
  const Bytes b = to_bytes(j.dump());
  EXPECT_EQ(check_memory_load_error(b, "c.gltf", "", "COLOR_0 is VEC4 of UNSIGNED_BYTE"), "");
}

TEST(Behaviour, SceneChoice) {
  Json j = tetra_json();
  j["nodes"] = {{{"mesh", 0}}, {{"mesh", 0}, {"translation", {5, 0, 0}}}};
  j["scenes"] = {{{"nodes", {0}}}, {{"nodes", {0, 1}}}};
  j["scene"] = 1;
  EXPECT_EQ(load_json(j).primitives.size(), 2u);
  j.erase("scene");  // no default: scene 0
  EXPECT_EQ(load_json(j).primitives.size(), 1u);
  j.erase("scenes");  // no scenes: every root node
  EXPECT_EQ(load_json(j).primitives.size(), 2u);
}

TEST(Behaviour, UnusedVerticesDoNotCountInTheBox) {
  Json j = tetra_json();
  Bytes bin = tetra_bin();
  std::vector<float> pos = {0, 0, 0, 2, 0, 0, 0, 1, 0, 0, 0, 1, 1000, 1000, 1000};
  j["meshes"][0]["primitives"][0]["attributes"]["POSITION"] =
      add_accessor(j, add_view(j, bin, raw(pos)), 5126, 5, "VEC3");
  const gd::Model m = load_json(j);
  EXPECT_EQ(check_model_invariants(m), "");
  EXPECT_EQ(m.primitives[0].vertices.size(), 4u);  // the fifth position is not used
}

TEST(Behaviour, AccessorWithoutBufferViewReadsZeros) {
  Json j = tetra_textured_json(data_uri(tetra_uv_bin()),
                               "data:image/png;base64," + base64(make_png(2, 2, 3)));
  j["accessors"][2].erase("bufferView");
  const gd::Model m = load_json(j);
  for (const gd::Vertex& v : m.primitives[0].vertices) EXPECT_EQ(v.uv, glm::vec2(0.0f));
}

TEST(Behaviour, GlbLoads) {
  const Bytes glb = make_glb(tetra_json(""), tetra_bin());
  const gd::Model m = gd::load_model_from_memory(glb.data(), glb.size(), "t.glb", "");
  EXPECT_EQ(triangle_total(m), 4u);
  EXPECT_EQ(m.source, "t.glb");
}

TEST(Behaviour, FileNameExtensionDoesNotMatter) {
  TempDir dir;
  EXPECT_NO_THROW(
      gd::load_model(dir.write("really_a_glb.gltf", make_glb(tetra_json(""), tetra_bin()))));
  EXPECT_NO_THROW(gd::load_model(dir.write("really_json.glb", tetra_json().dump())));
}

}  // namespace
}  // namespace gd::test
