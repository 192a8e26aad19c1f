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
  unsigned long long used = 0;  // the last frame drawn with it
};

// Atlases kept for text sizes not drawn in the current frame. A frame uses a handful of sizes,
// but +/- and window resizes reach new ones all lecture long: unbounded, the atlases grew the
// viewer's memory by about 0.4 MiB a size (window.soak).
constexpr size_t kKeptAtlases = 8;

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

  std::shared_ptr<const FontFace> face;
  std::map<int, std::unique_ptr<FontTexture>> fonts;  // by em size in whole pixels

  Impl(const Model& model, std::shared_ptr<const FontFace> font)
      : meshes(model), face(std::move(font)) {
    hud_screen = hud.uniform("u_screen");
    hud_font = hud.uniform("u_font");
  }

  ~Impl() {
    for (auto& [size, f] : fonts) glDeleteTextures(1, &f->texture);
  }

  unsigned long long frame_number = 0;

  // The least recently drawn atlas goes, never one the current frame uses.
  void evict_unused_atlas() {
    auto oldest = fonts.end();
    for (auto it = fonts.begin(); it != fonts.end(); ++it)
      if (it->second->used != frame_number &&
          (oldest == fonts.end() || it->second->used < oldest->second->used))
        oldest = it;
    if (oldest == fonts.end()) return;
    glDeleteTextures(1, &oldest->second->texture);
    fonts.erase(oldest);
  }

  FontTexture& font(float em_px) {
    const int key = baked_em_px(em_px);
    auto it = fonts.find(key);
    if (it != fonts.end()) {
      it->second->used = frame_number;
      return *it->second;
    }
    if (fonts.size() >= kKeptAtlases) evict_unused_atlas();
    auto f = std::make_unique<FontTexture>(FontTexture{FontAtlas(*face, em_px), 0, frame_number});
    glGenTextures(1, &f->texture);
    glBindTexture(GL_TEXTURE_2D, f->texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, f->atlas.width(), f->atlas.height(), 0, GL_RED,
                 GL_UNSIGNED_BYTE, f->atlas.pixels().data());
    f->atlas.release_pixels();
    // Nearest: glyphs are placed on whole pixels and sampled texel for texel.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return *fonts.emplace(key, std::move(f)).first->second;
  }

  void add_text(std::vector<HudVertex>& v, const FontAtlas& atlas, const std::string& text, float x,
                float baseline, const glm::vec4& color) {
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
    for (const Label& l : frame.labels) {
      if (!l.shown) continue;
      FontTexture& f = font(l.size_px);
      const float w = f.atlas.metrics().measure(l.text);
      const float x = l.at.x - w * 0.5f, base = l.at.y + f.atlas.metrics().em * 0.35f;
      std::vector<HudVertex> v;
      // A dark shadow keeps the letter readable over rings and grid.
      add_text(v, f.atlas, l.text, x + 1.5f, base + 1.5f, {0, 0, 0, 0.85f});
      add_text(v, f.atlas, l.text, x, base, l.color);
      draw_quads(f, v);
    }
  }

  // Strokes as quads (core GL has no wide lines): one quad a segment, dashes cut along it.
  void draw_strokes(const FrameData& frame) {
    if (frame.fills.empty() && frame.strokes.empty()) return;
    FontTexture& f = font(12.0f);  // any atlas: only its solid texel is sampled
    std::vector<HudVertex> v;
    for (const Fill& fill : frame.fills)
      add_rect(v, f.atlas, {fill.rect.x, fill.rect.y}, {fill.rect.z, fill.rect.w}, fill.color);
    const glm::vec2 uv = f.atlas.solid_uv();
    const auto segment = [&](glm::vec2 a, glm::vec2 b, float w, const glm::vec4& c) {
      const glm::vec2 d = b - a;
      const float len = glm::length(d);
      if (len < 1e-3f) return;
      const glm::vec2 n = glm::vec2(-d.y, d.x) / len * (0.5f * w);
      const HudVertex p0{a + n, c, uv}, p1{b + n, c, uv}, p2{b - n, c, uv}, p3{a - n, c, uv};
      v.insert(v.end(), {p0, p1, p2, p0, p2, p3});
    };
    for (const Stroke& s : frame.strokes) {
      float phase = 0.0f;  // along the dash pattern, carried over the polyline's corners
      for (size_t i = 1; i < s.points.size(); ++i) {
        const glm::vec2 a = s.points[i - 1], b = s.points[i];
        if (s.dash <= 0.0f) {
          segment(a, b, s.width, s.color);
          continue;
        }
        const float len = glm::length(b - a);
        for (float t = 0.0f; t < len;) {
          const float in_period = std::fmod(phase, 2.0f * s.dash);
          const float step =
              std::min(len - t, (in_period < s.dash ? s.dash : 2.0f * s.dash) - in_period);
          if (in_period < s.dash)
            segment(a + (b - a) * (t / len), a + (b - a) * ((t + step) / len), s.width, s.color);
          t += step;
          phase += step;
        }
      }
    }
    draw_quads(f, v);
  }

  // The block's panel at the rectangle the frame builder placed it at, its lines inside.
  void draw_hud_block(const HudBlock& b) {
    if (b.lines.empty()) return;
    FontTexture& f = font(b.size_px);
    const TextMetrics& m = f.atlas.metrics();
    const glm::vec2 origin(b.rect.x, b.rect.y);
    std::vector<HudVertex> v;
    add_rect(v, f.atlas, origin, glm::vec2(b.rect.z, b.rect.w), b.panel);
    float baseline = origin.y + m.pad + m.ascent;
    for (const HudLine& l : b.lines) {
      add_text(v, f.atlas, l.text, origin.x + m.pad, baseline, l.color);
      baseline += m.line_height;
    }
    draw_quads(f, v);
  }
};

Renderer::Renderer(const Model& model, std::shared_ptr<const FontFace> font)
    : impl_(std::make_unique<Impl>(model, std::move(font))) {}

Renderer::~Renderer() = default;

size_t Renderer::text_atlases() const { return impl_->fonts.size(); }

void Renderer::draw(const FrameData& frame) {
  Impl& r = *impl_;
  ++r.frame_number;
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
  r.draw_strokes(frame);  // plots: their backgrounds and curves, under their text
  for (const HudBlock& b : frame.hud) r.draw_hud_block(b);

  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace gd
