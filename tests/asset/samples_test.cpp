// Every Khronos sample model in tests/data/gltf-samples loads, with the counts, colours, images and
// transforms it is known to have.
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "asset/gltf_loader.h"
#include "asset_test_support.h"

namespace gd::test {
namespace {

namespace fs = std::filesystem;

gd::Model load_sample(const std::string& file) {
  return gd::load_model((samples_dir() / file).string());
}

Json read_json(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return Json::parse(ss.str());
}

// Raw float VEC3 data of an accessor, read independently of the loader (from the JSON and the
// base64 buffer), to compare the loader's transforms with.
std::vector<glm::vec3> raw_vec3(const Json& j, int accessor) {
  const Json& a = j["accessors"][accessor];
  const Json& bv = j["bufferViews"][a["bufferView"].get<int>()];
  const std::string uri = j["buffers"][bv["buffer"].get<int>()]["uri"];
  const Bytes buf = base64_decode(uri.substr(uri.find(',') + 1));
  const std::size_t stride = bv.value("byteStride", 12);
  const std::size_t base = bv.value("byteOffset", 0) + a.value("byteOffset", 0);
  std::vector<glm::vec3> out(a["count"].get<std::size_t>());
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (base + i * stride + 12 > buf.size())
      throw std::runtime_error("sample accessor out of range");
    std::memcpy(&out[i], buf.data() + base + i * stride, 12);
  }
  return out;
}

// Checks that the loader's vertices are `linear` applied to the raw positions, up to the uniform
// scale and translation of the unit-box fit: (v_i - v_0) = k * linear * (r_i - r_0) for one k > 0.
// Returns the largest deviation relative to the primitive's size.
double similarity_error(const std::vector<gd::Vertex>& v, const std::vector<glm::vec3>& raw,
                        const glm::dmat3& linear) {
  double num = 0, den = 0;
  std::vector<glm::dvec3> a(v.size()), b(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    a[i] = glm::dvec3(v[i].position) - glm::dvec3(v[0].position);
    b[i] = linear * (glm::dvec3(raw[i]) - glm::dvec3(raw[0]));
    num += glm::dot(a[i], b[i]);
    den += glm::dot(b[i], b[i]);
  }
  const double k = num / den;
  if (!(k > 0.0)) return 1.0;  // not even the same orientation
  double worst = 0, size = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    worst = std::max(worst, glm::length(a[i] - k * b[i]));
    size = std::max(size, glm::length(a[i]));
  }
  return worst / size;
}

TEST(Samples, EveryFileLoads) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(samples_dir())) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".gltf" && ext != ".glb") continue;
    SCOPED_TRACE(entry.path().string());
    gd::Model m;
    ASSERT_NO_THROW(m = gd::load_model(entry.path().string()));
    EXPECT_EQ(m.source, entry.path().string());
    EXPECT_EQ(check_model_invariants(m), "");
    ++count;
  }
  EXPECT_GE(count, 7);
}

TEST(Samples, Box) {
  const gd::Model m = load_sample("Box.gltf");
  ASSERT_EQ(m.primitives.size(), 1u);
  EXPECT_EQ(triangle_total(m), 12u);
  EXPECT_EQ(m.primitives[0].image, -1);
  EXPECT_TRUE(m.images.empty());
  EXPECT_FLOAT_EQ(m.primitives[0].base_color.r, 0.8f);
  EXPECT_FLOAT_EQ(m.primitives[0].base_color.g, 0.0f);
  EXPECT_FLOAT_EQ(m.primitives[0].base_color.a, 1.0f);
  // A unit cube: every extent is 1, so every coordinate is +-0.5 after the fit.
  for (const gd::Vertex& v : m.primitives[0].vertices) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(std::fabs(v.position[c]), 0.5f, 1e-6f);
    // Axis-aligned faces: each normal is a unit axis, and points away from the centre.
    EXPECT_GT(glm::dot(v.normal, v.position), 0.0f);
  }
  EXPECT_EQ(check_model_invariants(m), "");
}

TEST(Samples, BoxTexturedHasA256x256Rgba8Image) {
  const gd::Model m = load_sample("BoxTextured.gltf");
  ASSERT_EQ(m.primitives.size(), 1u);
  EXPECT_EQ(triangle_total(m), 12u);
  ASSERT_EQ(m.images.size(), 1u);
  EXPECT_EQ(m.primitives[0].image, 0);
  EXPECT_EQ(m.images[0].width, 256);
  EXPECT_EQ(m.images[0].height, 256);
  ASSERT_EQ(m.images[0].rgba.size(), 256u * 256u * 4u);
  // The PNG is RGB: every alpha is 255 after the conversion to RGBA8, and the picture is not blank.
  bool varied = false;
  for (std::size_t i = 0; i < m.images[0].rgba.size(); i += 4) {
    ASSERT_EQ(m.images[0].rgba[i + 3], 255);
    varied = varied || m.images[0].rgba[i] != m.images[0].rgba[0];
  }
  EXPECT_TRUE(varied);
  bool uv_varied = false;
  for (const gd::Vertex& v : m.primitives[0].vertices)
    uv_varied = uv_varied || v.uv != m.primitives[0].vertices[0].uv;
  EXPECT_TRUE(uv_varied);
}

TEST(Samples, BoxVertexColorsHasColours) {
  const gd::Model m = load_sample("BoxVertexColors.gltf");
  ASSERT_EQ(m.primitives.size(), 1u);
  EXPECT_EQ(triangle_total(m), 12u);
  int coloured = 0;
  for (const gd::Vertex& v : m.primitives[0].vertices) {
    if (v.color != glm::vec4(1.0f)) ++coloured;
    EXPECT_EQ(v.color.a, 1.0f);  // VEC3 colours get alpha 1
  }
  EXPECT_GT(coloured, 0);
}

TEST(Samples, TriangleWithoutIndicesGetsIndicesAndAFlatNormal) {
  const gd::Model m = load_sample("TriangleWithoutIndices.gltf");
  ASSERT_EQ(m.primitives.size(), 1u);
  ASSERT_EQ(m.primitives[0].indices.size(), 3u);
  ASSERT_EQ(m.primitives[0].vertices.size(), 3u);
  // The triangle lies in z = 0, counter-clockwise seen from +z: flat, with the face normal +z.
  const gd::Primitive& p = m.primitives[0];
  EXPECT_TRUE(p.flat_normals);
  for (const gd::Vertex& v : p.vertices) EXPECT_NEAR(v.position.z, 0.0f, 1e-6f);
  const glm::vec3 a = p.vertices[p.indices[0]].position, b = p.vertices[p.indices[1]].position,
                  c = p.vertices[p.indices[2]].position;
  EXPECT_GT(glm::cross(b - a, c - a).z, 0.0f);
  EXPECT_EQ(check_model_invariants(m), "");
}

TEST(Samples, Triangle) {
  const gd::Model m = load_sample("Triangle.gltf");
  ASSERT_EQ(m.primitives.size(), 1u);
  EXPECT_EQ(triangle_total(m), 1u);
  EXPECT_EQ(m.primitives[0].base_color, glm::vec4(1.0f));  // no material: white
}

TEST(Samples, SimpleMeshesInstancesOneMeshTwice) {
  const gd::Model m = load_sample("SimpleMeshes.gltf");
  ASSERT_EQ(m.primitives.size(), 2u);
  EXPECT_EQ(triangle_total(m), 2u);
  ASSERT_EQ(m.primitives[0].vertices.size(), m.primitives[1].vertices.size());
  // Node 1 is node 0's mesh moved by +1 in x: the copies differ by one constant offset along x.
  const glm::vec3 d = m.primitives[1].vertices[0].position - m.primitives[0].vertices[0].position;
  EXPECT_GT(d.x, 0.0f);
  EXPECT_NEAR(d.y, 0.0f, 1e-6f);
  EXPECT_NEAR(d.z, 0.0f, 1e-6f);
  for (std::size_t i = 0; i < m.primitives[0].vertices.size(); ++i) {
    const glm::vec3 di =
        m.primitives[1].vertices[i].position - m.primitives[0].vertices[i].position;
    EXPECT_NEAR(glm::length(di - d), 0.0f, 1e-6f);
  }
}

TEST(Samples, OrientationTestBakesRotationsAndMatrices) {
  const fs::path file = samples_dir() / "OrientationTest.gltf";
  const gd::Model m = gd::load_model(file.string());
  ASSERT_EQ(m.primitives.size(), 13u);
  EXPECT_EQ(triangle_total(m), 524u);
  EXPECT_EQ(check_model_invariants(m), "");

  const Json j = read_json(file);
  // Scene roots in order: 5, 12, 10, 3, 1, 8, 11, 4, 7, 0, 9, 2, 6. Node 0 (ArrowX1: a rotation
  // quaternion) is the 10th root; node 1 (ArrowX2: a matrix) the 5th.
  const std::vector<int> roots = j["scenes"][0]["nodes"].get<std::vector<int>>();
  ASSERT_EQ(roots[9], 0);
  ASSERT_EQ(roots[4], 1);

  {  // ArrowX1: rotation [x, y, z, w] = [-0.3007, 0, 0, 0.9537], -35 degrees about X, scale ~1.
    const Json& node = j["nodes"][0];
    const std::vector<double> r = node["rotation"].get<std::vector<double>>();
    const std::vector<double> s = node["scale"].get<std::vector<double>>();
    const int accessor =
        j["meshes"][node["mesh"].get<int>()]["primitives"][0]["attributes"]["POSITION"];
    const std::vector<glm::vec3> raw = raw_vec3(j, accessor);
    const gd::Primitive& p = m.primitives[9];
    ASSERT_EQ(p.vertices.size(), raw.size());
    const glm::dmat3 S(glm::dvec3(s[0], 0, 0), glm::dvec3(0, s[1], 0), glm::dvec3(0, 0, s[2]));
    const glm::dmat3 right = glm::mat3_cast(glm::dquat(r[3], r[0], r[1], r[2])) * S;
    EXPECT_LT(similarity_error(p.vertices, raw, right), 1e-5);
    // The other component order, glm::dquat(x, y, z, w), is a different rotation: the test can
    // tell.
    const glm::dmat3 wrong = glm::mat3_cast(glm::normalize(glm::dquat(r[0], r[1], r[2], r[3]))) * S;
    EXPECT_GT(similarity_error(p.vertices, raw, wrong), 0.1);
    // Concretely: the quaternion is a 35 degree turn, and the arrow sits on the +X side
    // (translation 5).
    EXPECT_NEAR(glm::degrees(2.0 * std::acos(r[3])), 35.0, 0.01);
    glm::vec3 centre(0.0f);
    for (const gd::Vertex& v : p.vertices)
      centre += v.position / static_cast<float>(p.vertices.size());
    EXPECT_GT(centre.x, 0.25f);
  }
  {  // ArrowX2: a column-major matrix (5 degrees about X, translation -5 in x).
    const Json& node = j["nodes"][1];
    const std::vector<double> mat = node["matrix"].get<std::vector<double>>();
    const int accessor =
        j["meshes"][node["mesh"].get<int>()]["primitives"][0]["attributes"]["POSITION"];
    const std::vector<glm::vec3> raw = raw_vec3(j, accessor);
    const gd::Primitive& p = m.primitives[4];
    ASSERT_EQ(p.vertices.size(), raw.size());
    const glm::dmat3 right(glm::make_mat4(mat.data()));
    EXPECT_LT(similarity_error(p.vertices, raw, right), 1e-5);
    EXPECT_GT(similarity_error(p.vertices, raw, glm::transpose(right)),
              1e-3);  // row-major would differ
    glm::vec3 centre(0.0f);
    for (const gd::Vertex& v : p.vertices)
      centre += v.position / static_cast<float>(p.vertices.size());
    EXPECT_LT(centre.x, -0.25f);
  }
}

TEST(Samples, GlbOfASampleLoadsTheSame) {
  // Repack Box.gltf as a .glb with its buffer in the BIN chunk: same result from both containers.
  Json j = read_json(samples_dir() / "Box.gltf");
  const std::string uri = j["buffers"][0]["uri"];
  const Bytes bin = base64_decode(uri.substr(uri.find(',') + 1));
  j["buffers"][0].erase("uri");
  TempDir dir;
  const gd::Model a = load_sample("Box.gltf");
  const gd::Model b = gd::load_model(dir.write("Box.glb", make_glb(j, bin)));
  ASSERT_EQ(a.primitives.size(), b.primitives.size());
  ASSERT_EQ(a.primitives[0].vertices.size(), b.primitives[0].vertices.size());
  for (std::size_t i = 0; i < a.primitives[0].vertices.size(); ++i) {
    EXPECT_EQ(a.primitives[0].vertices[i].position, b.primitives[0].vertices[i].position);
  }
  EXPECT_EQ(a.primitives[0].indices, b.primitives[0].indices);
}

}  // namespace
}  // namespace gd::test
