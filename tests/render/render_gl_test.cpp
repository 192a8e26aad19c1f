// The renderer on a headless context (EGL or OSMesa, whichever makes one): flat shading from the
// face for primitives without normals, back-face culling by material and by the handedness of an
// item's matrix. Each test ends with no GL error pending.
#include <glad/gl.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "platform/context.h"
#include "platform/gl_check.h"
#include "platform/offscreen.h"
#include "render/renderer.h"

namespace gd {
namespace {

constexpr int kW = 96, kH = 96;

class RenderGL : public ::testing::Test {
 protected:
  void SetUp() override {
    try {
      context_ = create_headless_context(Backend::Auto);
    } catch (const ContextError& e) {
      GTEST_SKIP() << "SKIPPED: no headless GL context: " << e.what();
    }
    target_ = std::make_unique<Offscreen>(kW, kH);
  }
  void TearDown() override {
    if (!context_) return;
    target_.reset();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "GL error pending at the end";
  }

  // One item drawing the model, seen from `eye` towards the origin; RGBA, bottom-up.
  std::vector<std::uint8_t> render(const Model& model, const glm::mat4& item, glm::vec3 eye) {
    Renderer renderer(model, hud_font());
    FrameData f;
    f.width = kW;
    f.height = kH;
    f.view = glm::lookAt(eye, glm::vec3(0.0f), glm::vec3(0, 1, 0));
    f.proj = glm::perspective(glm::radians(40.0f), 1.0f, 0.1f, 20.0f);
    f.items.push_back({MeshId::Model, item, glm::vec4(1.0f)});
    target_->bind();
    renderer.draw(f);
    gl_check("drawing a test frame");
    return target_->read_rgba();
  }

  std::unique_ptr<GlContext> context_;
  std::unique_ptr<Offscreen> target_;
};

// Pixels that are not FrameData's clear colour.
int drawn(const std::vector<std::uint8_t>& rgba) {
  const FrameData f;
  int n = 0;
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    const auto level = [](float c) { return static_cast<int>(c * 255.0f + 0.5f); };
    if (std::abs(rgba[i] - level(f.clear.r)) > 1 || std::abs(rgba[i + 1] - level(f.clear.g)) > 1 ||
        std::abs(rgba[i + 2] - level(f.clear.b)) > 1)
      ++n;
  }
  return n;
}

// A unit cube: 8 shared corners and no normals (flat), or 24 vertices with a normal per face.
Model cube(bool flat) {
  static const int kFaces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                                   {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  const auto corner = [](int i) {
    return glm::vec3(i & 1 ? 0.5f : -0.5f, i & 2 ? 0.5f : -0.5f, i & 4 ? 0.5f : -0.5f);
  };
  Primitive p;
  p.base_color = {0.8f, 0.5f, 0.3f, 1.0f};
  p.flat_normals = flat;
  if (flat)
    for (int i = 0; i < 8; ++i) p.vertices.push_back({corner(i)});
  for (const auto& q : kFaces) {
    std::uint32_t v[4];
    const glm::vec3 n =
        glm::normalize(glm::cross(corner(q[1]) - corner(q[0]), corner(q[2]) - corner(q[0])));
    for (int k = 0; k < 4; ++k) {
      if (flat) {
        v[k] = static_cast<std::uint32_t>(q[k]);
      } else {
        v[k] = static_cast<std::uint32_t>(p.vertices.size());
        p.vertices.push_back({corner(q[k]), n});
      }
    }
    p.indices.insert(p.indices.end(), {v[0], v[1], v[2], v[0], v[2], v[3]});
  }
  Model m;
  m.primitives.push_back(p);
  return m;
}

TEST_F(RenderGL, FlatPrimitiveLooksLikeOneWithFaceNormals) {
  const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), 0.6f, glm::normalize(glm::vec3(1, 2, 0.5f)));
  const glm::vec3 eye(0.0f, 0.8f, 2.6f);
  const std::vector<std::uint8_t> flat = render(cube(true), turn, eye);
  const std::vector<std::uint8_t> given = render(cube(false), turn, eye);
  ASSERT_GT(drawn(flat), kW * kH / 10);
  int worst = 0, beyond = 0;
  for (std::size_t i = 0; i < flat.size(); ++i) {
    const int d = std::abs(flat[i] - given[i]);
    worst = std::max(worst, d);
    beyond += d > 2;
  }
  // The derivative normal is the face's up to float rounding: a level or two at most.
  EXPECT_LE(worst, 2);
  EXPECT_EQ(beyond, 0);
}

// One triangle in z = 0, counter-clockwise seen from +z.
Model triangle(bool double_sided) {
  Primitive p;
  p.vertices = {{{-0.5f, -0.5f, 0.0f}, {0, 0, 1}},
                {{0.5f, -0.5f, 0.0f}, {0, 0, 1}},
                {{0.0f, 0.5f, 0.0f}, {0, 0, 1}}};
  p.indices = {0, 1, 2};
  p.double_sided = double_sided;
  Model m;
  m.primitives.push_back(p);
  return m;
}

TEST_F(RenderGL, BackFacesAreCulledUnlessTheMaterialIsDoubleSided) {
  const glm::mat4 id(1.0f);
  const glm::vec3 front(0, 0, 2), back(0, 0, -2);
  EXPECT_GT(drawn(render(triangle(false), id, front)), 200);
  EXPECT_EQ(drawn(render(triangle(false), id, back)), 0);
  EXPECT_GT(drawn(render(triangle(true), id, back)), 200);
}

TEST_F(RenderGL, AMirroringItemMatrixKeepsTheOutsideFront) {
  // Mirrored in x, the triangle's outside still faces +z; on screen it now winds clockwise.
  const glm::mat4 mirror = glm::scale(glm::mat4(1.0f), glm::vec3(-1, 1, 1));
  EXPECT_GT(drawn(render(triangle(false), mirror, glm::vec3(0, 0, 2))), 200);
  EXPECT_EQ(drawn(render(triangle(false), mirror, glm::vec3(0, 0, -2))), 0);
}

// Every HUD size the lecturer reaches with +/- bakes an atlas; old ones go, so the viewer's
// memory stays flat over a lecture, and a size drawn again is baked again and drawn the same.
TEST_F(RenderGL, TextAtlasesStayFewWhateverSizesAreDrawn) {
  Renderer renderer(Model{}, hud_font());
  const auto hud_frame = [](float em) {
    FrameData f;
    f.width = kW;
    f.height = kH;
    HudBlock b;
    b.size_px = em;
    b.lines.push_back({"Wq", glm::vec4(1.0f)});
    b.rect = {2.0f, 2.0f, 90.0f, 60.0f};
    f.hud.push_back(b);
    return f;
  };
  target_->bind();
  renderer.draw(hud_frame(14.0f));
  const std::vector<std::uint8_t> first = target_->read_rgba();
  EXPECT_GT(drawn(first), 20);
  for (int em = 15; em < 60; ++em) {
    renderer.draw(hud_frame(static_cast<float>(em)));
    EXPECT_LE(renderer.text_atlases(), 9u) << "after " << em << " px";
  }
  renderer.draw(hud_frame(14.0f));
  EXPECT_EQ(target_->read_rgba(), first);
  gl_check("drawing text at many sizes");
}

}  // namespace
}  // namespace gd

namespace gd {
namespace {

// A vertical line through the middle of a 64 px wide frame `height` rows tall: how many pixels
// of its middle row it covers.
int line_pixels_across(int height) {
  Offscreen target(64, height);
  Renderer renderer(Model{}, hud_font());
  FrameData f;
  f.width = 64;
  f.height = height;
  f.view = glm::lookAt(glm::vec3(0.013f, 0, 3), glm::vec3(0.013f, 0, 0), glm::vec3(0, 1, 0));
  f.proj = glm::perspective(glm::radians(40.0f), 64.0f / static_cast<float>(height), 0.1f, 20.0f);
  f.lines = {{{0, -0.5f, 0}, glm::vec4(1)}, {{0, 0.5f, 0}, glm::vec4(1)}};
  target.bind();
  renderer.draw(f);
  gl_check("drawing a line");
  const std::vector<std::uint8_t> rgba = target.read_rgba();
  const std::vector<std::uint8_t> row(rgba.begin() + (height / 2) * 64 * 4,
                                      rgba.begin() + (height / 2 + 1) * 64 * 4);
  return drawn(row);
}

TEST_F(RenderGL, LinesAreOnePixelUpToFullHdAndTwoAtFourK) {
  EXPECT_EQ(line_pixels_across(1080), 1);
  EXPECT_EQ(line_pixels_across(2160), 2);
}

}  // namespace
}  // namespace gd
