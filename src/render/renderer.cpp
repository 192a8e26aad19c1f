#include "render/renderer.h"

#include <array>
#include <cmath>
#include <cstddef>

#include <glm/gtc/type_ptr.hpp>

#include "render/font.h"
#include "render/gpu_mesh.h"
#include "render/shader_program.h"
#include "render/shader_sources.h"
#include "render/shapes.h"

namespace gd {

namespace {

struct HudVertex {
  glm::vec2 position;
  glm::vec4 color;
  glm::vec2 uv;
};

// A streamed vertex buffer for lines and HUD quads, refilled each frame.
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

GLuint upload_texture(const Image& img) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // Rows go up top row first: glTF's uv (0,0) is the image's top-left, so no flip is needed.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.width, img.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               img.rgba.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  return t;
}

struct FontTexture {
  FontAtlas atlas;
  GLuint texture = 0;
};

}  // namespace

struct Renderer::Impl {
  ShaderProgram mesh{"mesh", shaders::mesh_vert, shaders::mesh_frag};
  ShaderProgram line{"line", shaders::line_vert, shaders::line_frag};
  ShaderProgram hud{"hud", shaders::hud_vert, shaders::hud_frag};
  struct {
    GLint view_proj, model, normal_matrix, color, textured, texture, light_dir;
  } mu{};
  GLint line_view_proj = -1, hud_screen = -1, hud_font = -1;

  struct ModelPart {
    GpuMesh mesh;
    glm::vec4 base_color;
    GLuint texture;
  };
  std::vector<ModelPart> model_parts;
  std::vector<GLuint> model_textures;
  std::vector<std::unique_ptr<GpuMesh>> shapes;  // indexed by MeshId (Model slot empty)
  StreamMesh tube_mesh;

  StreamBuffer lines{[] {
    float_attrib(kAttribPosition, 3, sizeof(LineVertex), offsetof(LineVertex, position));
    float_attrib(kAttribColor, 4, sizeof(LineVertex), offsetof(LineVertex, color));
  }};
  StreamBuffer quads{[] {
    float_attrib(kAttribPosition, 2, sizeof(HudVertex), offsetof(HudVertex, position));
    float_attrib(kAttribColor, 4, sizeof(HudVertex), offsetof(HudVertex, color));
    float_attrib(kAttribUv, 2, sizeof(HudVertex), offsetof(HudVertex, uv));
  }};

  std::shared_ptr<const FontFace> face;
  std::map<int, std::unique_ptr<FontTexture>> fonts;  // by em size in whole pixels

  Impl(const Model& model, std::shared_ptr<const FontFace> font) : face(std::move(font)) {
    mu.view_proj = mesh.uniform("u_view_proj");
    mu.model = mesh.uniform("u_model");
    mu.normal_matrix = mesh.uniform("u_normal_matrix");
    mu.color = mesh.uniform("u_color");
    mu.textured = mesh.uniform("u_textured");
    mu.texture = mesh.uniform("u_texture");
    mu.light_dir = mesh.uniform("u_light_dir");
    line_view_proj = line.uniform("u_view_proj");
    hud_screen = hud.uniform("u_screen");
    hud_font = hud.uniform("u_font");

    for (const Image& img : model.images) model_textures.push_back(upload_texture(img));
    for (const Primitive& p : model.primitives) {
      const GLuint tex = p.image >= 0 && p.image < static_cast<int>(model_textures.size())
                             ? model_textures[static_cast<size_t>(p.image)]
                             : 0;
      model_parts.push_back({GpuMesh(p), p.base_color, tex});
    }
    shapes.resize(static_cast<size_t>(MeshId::Count));
    const auto put = [&](MeshId id, const Primitive& p) {
      shapes[static_cast<size_t>(id)] = std::make_unique<GpuMesh>(p);
    };
    put(MeshId::RingOuter, make_torus(kRingRadius[0], kRingTube, 128, 12));
    put(MeshId::RingMiddle, make_torus(kRingRadius[1], kRingTube, 128, 12));
    put(MeshId::RingInner, make_torus(kRingRadius[2], kRingTube, 128, 12));
    put(MeshId::HaloOuter, make_torus(kRingRadius[0], kHaloTube, 128, 12));
    put(MeshId::HaloMiddle, make_torus(kRingRadius[1], kHaloTube, 128, 12));
    put(MeshId::HaloInner, make_torus(kRingRadius[2], kHaloTube, 128, 12));
    put(MeshId::Cylinder, make_cylinder(16));
    put(MeshId::Cone, make_cone(24));
    put(MeshId::Sphere, make_sphere(10, 16));
  }

  ~Impl() {
    for (GLuint t : model_textures) glDeleteTextures(1, &t);
    for (auto& [size, f] : fonts) glDeleteTextures(1, &f->texture);
  }

  FontTexture& font(float em_px) {
    const int key = baked_em_px(em_px);
    auto it = fonts.find(key);
    if (it != fonts.end()) return *it->second;
    auto f = std::make_unique<FontTexture>(FontTexture{FontAtlas(*face, em_px), 0});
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

  void draw_item(const DrawItem& item) {
    glUniformMatrix4fv(mu.model, 1, GL_FALSE, glm::value_ptr(item.model));
    const glm::mat3 nm = glm::transpose(glm::inverse(glm::mat3(item.model)));
    glUniformMatrix3fv(mu.normal_matrix, 1, GL_FALSE, glm::value_ptr(nm));
    if (item.mesh == MeshId::Model) {
      for (const ModelPart& part : model_parts) {
        glUniform4fv(mu.color, 1, glm::value_ptr(part.base_color * item.color));
        glUniform1i(mu.textured, part.texture != 0);
        glBindTexture(GL_TEXTURE_2D, part.texture);
        part.mesh.draw();
      }
      return;
    }
    glUniform4fv(mu.color, 1, glm::value_ptr(item.color));
    glUniform1i(mu.textured, 0);
    shapes[static_cast<size_t>(item.mesh)]->draw();
  }

  // A tube is meshed in world space: identity model and normal matrices.
  void draw_tube(const Tube& t) {
    constexpr int kTubeSides = 16;  // as the Cylinder the rods used
    const glm::mat4 model(1.0f);
    const glm::mat3 normal_matrix(1.0f);
    glUniformMatrix4fv(mu.model, 1, GL_FALSE, glm::value_ptr(model));
    glUniformMatrix3fv(mu.normal_matrix, 1, GL_FALSE, glm::value_ptr(normal_matrix));
    glUniform4fv(mu.color, 1, glm::value_ptr(t.color));
    glUniform1i(mu.textured, 0);
    tube_mesh.draw(make_tube(t.points, t.radius, kTubeSides));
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
      const float w = f.atlas.metrics().measure(l.text);
      const float x = px.x - w * 0.5f, base = px.y + f.atlas.metrics().em * 0.35f;
      std::vector<HudVertex> v;
      // A dark shadow keeps the letter readable over rings and grid.
      add_text(v, f.atlas, l.text, x + 1.5f, base + 1.5f, {0, 0, 0, 0.85f});
      add_text(v, f.atlas, l.text, x, base, l.color);
      draw_quads(f, v);
    }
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
  const glm::mat4 vp = frame.proj * frame.view;

  // 1. Opaque meshes. Alpha is not written: the image stays opaque (the clear's alpha) even where
  // a model's material has an alpha below 1.
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  glUseProgram(r.mesh.id());
  glUniformMatrix4fv(r.mu.view_proj, 1, GL_FALSE, glm::value_ptr(vp));
  glUniform3fv(r.mu.light_dir, 1, glm::value_ptr(glm::normalize(frame.light_dir)));
  glUniform1i(r.mu.texture, 0);
  glActiveTexture(GL_TEXTURE0);
  for (const DrawItem& item : frame.items)
    if (item.color.a >= 1.0f) r.draw_item(item);
  for (const Tube& t : frame.tubes)
    if (t.color.a >= 1.0f) r.draw_tube(t);

  // 2. Grid and world axes.
  glUseProgram(r.line.id());
  glUniformMatrix4fv(r.line_view_proj, 1, GL_FALSE, glm::value_ptr(vp));
  r.lines.draw(frame.lines, GL_LINES);

  // 3. Translucent meshes (lock halos) over the opaque scene, without writing depth.
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glEnable(GL_BLEND);
  // Colour blends by source alpha; alpha itself accumulates towards 1, so the PNG stays opaque
  // where a translucent HUD panel or halo was drawn over the opaque scene.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  glUseProgram(r.mesh.id());
  for (const DrawItem& item : frame.items)
    if (item.color.a < 1.0f) r.draw_item(item);
  for (const Tube& t : frame.tubes)
    if (t.color.a < 1.0f) r.draw_tube(t);

  // 4. Labels and HUD on top.
  glDisable(GL_DEPTH_TEST);
  glUseProgram(r.hud.id());
  glUniform2f(r.hud_screen, static_cast<float>(frame.width), static_cast<float>(frame.height));
  glUniform1i(r.hud_font, 0);
  r.draw_labels(frame);
  for (const HudBlock& b : frame.hud) r.draw_hud_block(b);

  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace gd
