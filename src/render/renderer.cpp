#include "render/renderer.h"

#include <array>
#include <cmath>
#include <cstddef>

#include <glm/gtc/type_ptr.hpp>

#include "render/font.h"
#include "render/mesh_pass.h"
#include "render/shader_program.h"
#include "render/shader_sources.h"

namespace gd {

namespace {

struct HudVertex {
  glm::vec2 position;
  glm::vec4 color;
  glm::vec2 uv;
};

// A streamed vertex buffer for HUD quads, refilled each frame.
class StreamBuffer {
 public:
  template <typename Setup>
  explicit StreamBuffer(Setup setup) {
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    setup();
    glBindVertexArray(0);
  }
  ~StreamBuffer() {
    glDeleteBuffers(1, &vbo);
    glDeleteVertexArrays(1, &vao);
  }
  template <typename T>
  void draw(const std::vector<T>& data, GLenum mode) {
    if (data.empty()) return;
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(T)), data.data(),
                 GL_STREAM_DRAW);
    glDrawArrays(mode, 0, static_cast<GLsizei>(data.size()));
  }
  GLuint vao = 0, vbo = 0;
};

void float_attrib(GLuint loc, GLint n, GLsizei stride, size_t offset) {
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, n, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset));
}

struct FontTexture {
  FontAtlas atlas;
  GLuint texture = 0;
};

}  // namespace

struct Renderer::Impl {
  MeshPass meshes;
  ShaderProgram hud{"hud", shaders::hud_vert, shaders::hud_frag};
  GLint hud_screen = -1, hud_font = -1;

  StreamBuffer quads{[] {
    float_attrib(kAttribPosition, 2, sizeof(HudVertex), offsetof(HudVertex, position));
    float_attrib(kAttribColor, 4, sizeof(HudVertex), offsetof(HudVertex, color));
    float_attrib(kAttribUv, 2, sizeof(HudVertex), offsetof(HudVertex, uv));
  }};

  std::vector<std::uint8_t> font_file;
  std::string font_path;
  std::map<int, std::unique_ptr<FontTexture>> fonts;  // by em size in whole pixels

  Impl(const Model& model, const std::string& font)
      : meshes(model), font_file(read_font_file(font)), font_path(font) {
    hud_screen = hud.uniform("u_screen");
    hud_font = hud.uniform("u_font");
  }

  ~Impl() {
    for (auto& [size, f] : fonts) glDeleteTextures(1, &f->texture);
  }

  FontTexture& font(float em_px) {
    const int key = std::max(6, static_cast<int>(std::lround(em_px)));
    auto it = fonts.find(key);
    if (it != fonts.end()) return *it->second;
    auto f = std::make_unique<FontTexture>(
        FontTexture{FontAtlas(font_file, font_path, static_cast<float>(key)), 0});
    glGenTextures(1, &f->texture);
    glBindTexture(GL_TEXTURE_2D, f->texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, f->atlas.width(), f->atlas.height(), 0, GL_RED,
                 GL_UNSIGNED_BYTE, f->atlas.pixels().data());
    // Nearest: glyphs are placed on whole pixels and sampled texel for texel.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return *fonts.emplace(key, std::move(f)).first->second;
  }

  void add_text(std::vector<HudVertex>& v, const FontAtlas& atlas, const std::string& text,
                float x, float baseline, const glm::vec4& color) {
    std::vector<GlyphQuad> glyphs;
    atlas.layout(text, x, baseline, glyphs);
    for (const GlyphQuad& g : glyphs) {
      const HudVertex a{g.p0, color, g.uv0}, b{{g.p1.x, g.p0.y}, color, {g.uv1.x, g.uv0.y}},
          c{g.p1, color, g.uv1}, d{{g.p0.x, g.p1.y}, color, {g.uv0.x, g.uv1.y}};
      v.insert(v.end(), {a, b, c, a, c, d});
    }
  }

  void add_rect(std::vector<HudVertex>& v, const FontAtlas& atlas, glm::vec2 p0, glm::vec2 p1,
                const glm::vec4& color) {
    const glm::vec2 uv = atlas.solid_uv();
    const HudVertex a{p0, color, uv}, b{{p1.x, p0.y}, color, uv}, c{p1, color, uv},
        d{{p0.x, p1.y}, color, uv};
    v.insert(v.end(), {a, b, c, a, c, d});
  }

  void draw_quads(FontTexture& f, const std::vector<HudVertex>& v) {
    glBindTexture(GL_TEXTURE_2D, f.texture);
    quads.draw(v, GL_TRIANGLES);
  }

  void draw_labels(const FrameData& frame) {
    const glm::mat4 vp = frame.proj * frame.view;
    for (const Label& l : frame.labels) {
      const glm::vec4 clip = vp * glm::vec4(l.world, 1.0f);
      if (clip.w <= 0.0f) continue;
      const glm::vec2 ndc(clip.x / clip.w, clip.y / clip.w);
      const glm::vec2 px((ndc.x + 1.0f) * 0.5f * static_cast<float>(frame.width),
                         (1.0f - ndc.y) * 0.5f * static_cast<float>(frame.height));
      FontTexture& f = font(l.size_px);
      const float w = f.atlas.measure(l.text);
      const float x = px.x - w * 0.5f, base = px.y + f.atlas.em() * 0.35f;
      std::vector<HudVertex> v;
      // A dark shadow keeps the letter readable over rings and grid.
      add_text(v, f.atlas, l.text, x + 1.5f, base + 1.5f, {0, 0, 0, 0.85f});
      add_text(v, f.atlas, l.text, x, base, l.color);
      draw_quads(f, v);
    }
  }

  void draw_hud_block(const FrameData& frame, const HudBlock& b) {
    if (b.lines.empty()) return;
    FontTexture& f = font(b.size_px);
    const float pad = std::round(f.atlas.em() * 0.45f);
    const float lh = f.atlas.line_height();
    float w = 0;
    for (const HudLine& l : b.lines) w = std::max(w, f.atlas.measure(l.text));
    const float h = lh * static_cast<float>(b.lines.size());
    const float margin = std::round(f.atlas.em() * 0.5f);
    const auto fw = static_cast<float>(frame.width), fh = static_cast<float>(frame.height);
    glm::vec2 origin;
    switch (b.anchor) {
      case Anchor::TopLeft: origin = {margin, margin}; break;
      case Anchor::TopRight: origin = {fw - margin - w - 2 * pad, margin}; break;
      case Anchor::BottomLeft: origin = {margin, fh - margin - h - 2 * pad}; break;
      case Anchor::BottomCentre:
        origin = {std::round((fw - w) * 0.5f) - pad, fh - margin - h - 2 * pad};
        break;
      case Anchor::Centre:
        origin = {std::round((fw - w) * 0.5f) - pad, std::round((fh - h) * 0.5f) - pad};
        break;
    }
    origin += glm::round(b.offset);
    std::vector<HudVertex> v;
    add_rect(v, f.atlas, origin, origin + glm::vec2(w + 2 * pad, h + 2 * pad), b.panel);
    float baseline = origin.y + pad + f.atlas.ascent();
    for (const HudLine& l : b.lines) {
      add_text(v, f.atlas, l.text, origin.x + pad, baseline, l.color);
      baseline += lh;
    }
    draw_quads(f, v);
  }
};

Renderer::Renderer(const Model& model, const std::string& font_path)
    : impl_(std::make_unique<Impl>(model, font_path)) {}

Renderer::~Renderer() = default;

void Renderer::draw(const FrameData& frame) {
  Impl& r = *impl_;
  glViewport(frame.x, frame.y, frame.width, frame.height);
  // The scissor keeps the clear inside this viewport (the other half of a split view stays).
  if (frame.clear_first) {
    glScissor(frame.x, frame.y, frame.width, frame.height);
    glEnable(GL_SCISSOR_TEST);
    glClearColor(frame.clear.r, frame.clear.g, frame.clear.b, frame.clear.a);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
  }
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);

  // 1. Opaque meshes. They write alpha 1: the image stays opaque even where a model's material
  // has an alpha below 1 (every clear is opaque too).
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  r.meshes.draw(frame, false);

  // 2. Grid and world axes.
  r.meshes.draw_lines(frame);

  // 3. Translucent meshes (lock halos) over the opaque scene, without writing depth.
  glEnable(GL_BLEND);
  // Colour blends by source alpha; alpha itself accumulates towards 1, so the PNG stays opaque
  // where a translucent HUD panel or halo was drawn over the opaque scene.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  r.meshes.draw(frame, true);

  // 4. Labels and HUD on top.
  glDisable(GL_DEPTH_TEST);
  glUseProgram(r.hud.id());
  glUniform2f(r.hud_screen, static_cast<float>(frame.width), static_cast<float>(frame.height));
  glUniform1i(r.hud_font, 0);
  r.draw_labels(frame);
  for (const HudBlock& b : frame.hud) r.draw_hud_block(frame, b);

  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace gd
