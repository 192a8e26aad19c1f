// The loader's parts on their own: URI policy, GLB container, JSON depth, triangulation, normals,
// accessor reads, image conversion.
#include <cmath>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "asset/accessor_read.h"
#include "asset/glb_container.h"
#include "asset/image_decode.h"
#include "asset/json_prescan.h"
#include "asset/normals.h"
#include "asset/problem.h"
#include "asset/triangulate.h"
#include "asset/uri_policy.h"
#include "asset_test_support.h"

namespace gd::test {
namespace {

using asset::Problem;

TEST(UriPolicy, AllowsDataAndConfinedRelativePaths) {
  EXPECT_TRUE(asset::check_uri("data:application/octet-stream;base64,AAAA").allowed);
  EXPECT_TRUE(asset::check_uri("data:image/png;base64,AAAA").allowed);
  for (const char* ok :
       {"a.bin", "sub/a.bin", "./a.bin", "a..b.bin", "..a/b", "my%20file.bin", "x/./y"}) {
    const asset::UriDecision d = asset::check_uri(ok);
    EXPECT_TRUE(d.allowed) << ok << ": " << d.why;
    EXPECT_EQ(d.kind, asset::UriKind::kRelativeFile);
  }
  EXPECT_EQ(asset::check_uri("my%20file+2.bin").path, "my file 2.bin");
}

TEST(UriPolicy, RefusesEscapesAndSchemes) {
  const std::pair<const char*, const char*> refused[] = {
      {"../a.bin", "'..' segment"},
      {"a/../../b", "'..' segment"},
      {"..", "'..' segment"},
      {"a/..", "'..' segment"},
      {"%2e%2e/a", "'..' segment"},
      {"%2E%2E%2Fa", "'..' segment"},
      {"/etc/passwd", "absolute path"},
      {"%2fetc/passwd", "absolute path"},
      {"a\\b", "backslash"},
      {"a%5cb", "backslash"},
      {"http://x/a.bin", "'http:'"},
      {"https://x/a.bin", "'https:'"},
      {"file:///etc/passwd", "'file:'"},
      {"ftp://x", "'ftp:'"},
      {"C:/x.bin", "'C:'"},
      {"a%3a/b", "':' in path"},
      {"a%00b", "NUL byte"},
      {"", "empty URI"},
      {"data:text/html,hi", "unsupported data: URI"},
      {"DATA:image/png;base64,AA", "unsupported data: URI"},
  };
  for (const auto& [uri, why] : refused) {
    const asset::UriDecision d = asset::check_uri(uri);
    EXPECT_FALSE(d.allowed) << uri;
    EXPECT_NE(d.why.find(why), std::string::npos) << uri << ": " << d.why;
  }
}

TEST(UriPolicy, DecodedSizeMatchesBase64) {
  for (std::size_t n = 1; n < 20; ++n) {
    const Bytes b(n, 0xAB);
    EXPECT_EQ(asset::data_uri_decoded_size(data_uri(b)), n);
  }
}

TEST(Glb, ParsesChunks) {
  const Bytes glb = make_glb(tetra_json(""), tetra_bin());
  const asset::GlbChunks c = asset::parse_glb(glb.data(), glb.size());
  ASSERT_NE(c.bin, nullptr);
  EXPECT_EQ(c.bin_size, 72u);
  EXPECT_EQ(c.json[0], '{');
  EXPECT_TRUE(asset::has_glb_magic(glb.data(), glb.size()));
  EXPECT_FALSE(asset::has_glb_magic(glb.data(), 3));
}

TEST(Glb, EveryTruncationIsRefused) {
  const Bytes glb = make_glb(tetra_json(""), tetra_bin());
  for (std::size_t n = 0; n < glb.size(); ++n) {
    EXPECT_THROW(asset::parse_glb(glb.data(), n), Problem) << n;
  }
}

TEST(JsonDepth, CountsOnlyOutsideStrings) {
  std::string deep(65, '[');
  EXPECT_THROW(asset::check_json_depth(deep.data(), deep.size()), Problem);
  const std::string in_string = "{\"a\": \"" + std::string(1000, '[') + "\\\"[[[\"}";
  EXPECT_NO_THROW(asset::check_json_depth(in_string.data(), in_string.size()));
  const std::string ok = std::string(64, '[') + std::string(64, ']');
  EXPECT_NO_THROW(asset::check_json_depth(ok.data(), ok.size()));
}

TEST(Triangulate, ListStripFan) {
  EXPECT_EQ(asset::triangle_list(asset::kModeTriangles, {0, 1, 2, 2, 1, 3}),
            (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3}));
  EXPECT_THROW(asset::triangle_list(asset::kModeTriangles, {0, 1}), Problem);
  // Strip 0 1 2 3 4: (0 1 2) (1 3 2) (2 3 4): every triangle keeps the first one's winding.
  EXPECT_EQ(asset::triangle_list(asset::kModeTriangleStrip, {0, 1, 2, 3, 4}),
            (std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}));
  // Fan 0 1 2 3: (1 2 0) (2 3 0).
  EXPECT_EQ(asset::triangle_list(asset::kModeTriangleFan, {0, 1, 2, 3}),
            (std::vector<std::uint32_t>{1, 2, 0, 2, 3, 0}));
  EXPECT_TRUE(asset::triangle_list(asset::kModeTriangleStrip, {0, 1}).empty());
  EXPECT_EQ(asset::triangle_count(asset::kModeTriangleFan, 10), 8u);
  EXPECT_EQ(asset::triangle_count(asset::kModeLines, 10), 0u);
}

TEST(Normals, FaceNormalNeverNaN) {
  const glm::vec3 n = asset::face_normal({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  EXPECT_EQ(n, glm::vec3(0, 0, 1));
  EXPECT_EQ(asset::face_normal({1, 1, 1}, {1, 1, 1}, {1, 1, 1}), glm::vec3(0, 1, 0));
  EXPECT_EQ(asset::face_normal({0, 0, 0}, {1, 1, 1}, {2, 2, 2}), glm::vec3(0, 1, 0));  // collinear
  const float big = std::numeric_limits<float>::max();
  const glm::vec3 b = asset::face_normal({-big, 0, 0}, {big, 0, 0}, {0, big, 0});
  EXPECT_NEAR(glm::length(b), 1.0f, 1e-6f);
}

TEST(Normals, NormalMatrixIsInverseTranspose) {
  // Non-uniform scale: a 45-degree normal in xy tilts towards the squashed axis.
  const glm::dmat3 s(glm::dvec3(2, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1));
  const glm::vec3 n = asset::unit_or(asset::normal_matrix(s) * glm::dvec3(1, 1, 0), glm::vec3(0));
  const glm::vec3 expected =
      glm::normalize(glm::vec3(glm::transpose(glm::inverse(glm::mat3(s))) * glm::vec3(1, 1, 0)));
  EXPECT_NEAR(glm::length(n - expected), 0.0f, 1e-6f);
  EXPECT_LT(n.x, n.y);
  // A mirror keeps the normal of the mirrored surface pointing out of it.
  const glm::dmat3 m(glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1));
  EXPECT_EQ(glm::vec3(asset::normal_matrix(m) * glm::dvec3(1, 0, 0)), glm::vec3(-1, 0, 0));
  // Singular (scale 0 in z): still finite, the flattened surface faces z.
  const glm::dmat3 flat(glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 0));
  EXPECT_EQ(asset::unit_or(asset::normal_matrix(flat) * glm::dvec3(0, 0, 1), glm::vec3(0)),
            glm::vec3(0, 0, 1));
}

TEST(Normals, FlatAndSmooth) {
  std::vector<gd::Vertex> v(4);
  v[0].position = {0, 0, 0};
  v[1].position = {1, 0, 0};
  v[2].position = {0, 1, 0};
  v[3].position = {0, 0, 1};
  std::vector<std::uint32_t> idx = {0, 1, 2, 0, 3, 1};
  const std::vector<glm::vec3> smooth = asset::smooth_normals(v, idx);
  EXPECT_NEAR(glm::length(smooth[0]), 1.0f, 1e-6f);
  EXPECT_EQ(smooth[2], glm::vec3(0, 0, 1));
  // Face normals follow the counter-clockwise winding.
  EXPECT_EQ(asset::face_normal(v[0].position, v[1].position, v[2].position), glm::vec3(0, 0, 1));
  EXPECT_EQ(asset::face_normal(v[0].position, v[3].position, v[1].position), glm::vec3(0, 1, 0));
}

TEST(Accessors, NormalizedAndStridedReads) {
  tinygltf::Model m;
  m.buffers.resize(1);
  m.buffers[0].data = {255, 0, 128, 7, 0, 0, 0xFF, 0xFF};
  tinygltf::BufferView bv;
  bv.buffer = 0;
  bv.byteLength = 8;
  bv.byteStride = 4;
  m.bufferViews.push_back(bv);
  tinygltf::Accessor a;
  a.bufferView = 0;
  a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  a.type = TINYGLTF_TYPE_VEC3;
  a.normalized = true;
  a.count = 2;
  m.accessors.push_back(a);
  const asset::AccessorView v = asset::view_accessor(m, 0);
  float c[3];
  asset::read_floats(v, 0, c, 3);
  EXPECT_FLOAT_EQ(c[0], 1.0f);
  EXPECT_FLOAT_EQ(c[1], 0.0f);
  EXPECT_NEAR(c[2], 128.0f / 255.0f, 1e-7f);
  asset::read_floats(v, 1, c, 3);
  EXPECT_FLOAT_EQ(c[0], 0.0f);
  EXPECT_FLOAT_EQ(c[2], 1.0f);
  // One element more runs past the bufferView; so does a stride below the element size.
  m.accessors[0].count = 3;
  EXPECT_THROW(asset::view_accessor(m, 0), Problem);
  m.accessors[0].count = 2;
  m.bufferViews[0].byteStride = 2;
  EXPECT_THROW(asset::view_accessor(m, 0), Problem);
  // A bufferView past the buffer's real data, and offsets that would overflow size_t.
  m.bufferViews[0].byteStride = 4;
  m.bufferViews[0].byteLength = 9;
  EXPECT_THROW(asset::view_accessor(m, 0), Problem);
  m.bufferViews[0].byteLength = 8;
  m.accessors[0].byteOffset = std::numeric_limits<std::size_t>::max() - 2;
  EXPECT_THROW(asset::view_accessor(m, 0), Problem);
  m.accessors[0].byteOffset = 0;
  m.bufferViews[0].byteOffset = std::numeric_limits<std::size_t>::max();
  EXPECT_THROW(asset::view_accessor(m, 0), Problem);
  EXPECT_THROW(asset::view_accessor(m, 1), Problem);
  EXPECT_THROW(asset::view_accessor(m, -1), Problem);
}

TEST(Accessors, CheckedArithmetic) {
  std::size_t out = 0;
  const std::size_t max = std::numeric_limits<std::size_t>::max();
  EXPECT_FALSE(asset::checked_add(max, 1, &out));
  EXPECT_TRUE(asset::checked_add(max - 1, 1, &out));
  EXPECT_EQ(out, max);
  EXPECT_FALSE(asset::checked_mul(std::size_t{1} << 62, 4, &out));
  EXPECT_TRUE(asset::checked_mul(0, max, &out));
  EXPECT_EQ(out, 0u);
}

TEST(Images, DecodeGivesRgba8ForEveryChannelCount) {
  for (int channels = 1; channels <= 4; ++channels) {
    const Bytes png = make_png(5, 3, channels);
    tinygltf::Image img;
    std::string err, warn;
    asset::ImageBudget budget;
    ASSERT_TRUE(asset::decode_image_rgba8(&img, 0, &err, &warn, 0, 0, png.data(),
                                          static_cast<int>(png.size()), &budget))
        << err;
    EXPECT_EQ(img.component, 4);
    EXPECT_EQ(img.bits, 8);
    ASSERT_EQ(img.image.size(), 5u * 3u * 4u);
    EXPECT_EQ(budget.decoded_bytes, 60u);
    // Pixel (x=2, y=1): first channel 2*16 + 64 = 96.
    const unsigned char* p = &img.image[(1 * 5 + 2) * 4];
    EXPECT_EQ(p[0], 96);
    if (channels <= 2) {
      EXPECT_EQ(p[1], 96);  // grey is spread to RGB
    }
    EXPECT_EQ(p[3], channels == 2 ? 104 : channels == 4 ? 120 : 255);
  }
}

TEST(Images, ToRgba8Converts) {
  std::vector<std::uint8_t> out;
  ASSERT_TRUE(asset::to_rgba8(2, 1, 1, 8, {10, 20}, out));
  EXPECT_EQ(out, (std::vector<std::uint8_t>{10, 10, 10, 255, 20, 20, 20, 255}));
  std::vector<unsigned char> sixteen(2 * 1 * 3 * 2);
  const std::uint16_t px[6] = {0xFF00, 0x1234, 0x0000, 0xFFFF, 0x8000, 0x00FF};
  std::memcpy(sixteen.data(), px, sizeof px);
  ASSERT_TRUE(asset::to_rgba8(2, 1, 3, 16, sixteen, out));
  EXPECT_EQ(out, (std::vector<std::uint8_t>{0xFF, 0x12, 0x00, 255, 0xFF, 0x80, 0x00, 255}));
  EXPECT_FALSE(asset::to_rgba8(2, 2, 3, 8, {1, 2, 3}, out));
  EXPECT_FALSE(asset::to_rgba8(1, 1, 5, 8, {1, 2, 3, 4, 5}, out));
}

TEST(Messages, OneLine) {
  EXPECT_EQ(asset::one_line("  a\nb\r\n\tc  "), "a b c");
  EXPECT_EQ(asset::first_line("\n\n first \nsecond"), "first");
  EXPECT_EQ(asset::one_line(std::string(5000, 'x')).size(), 603u);
  EXPECT_EQ(asset::quoted("a\nb"), "'a\\x0ab'");
}

}  // namespace
}  // namespace gd::test
