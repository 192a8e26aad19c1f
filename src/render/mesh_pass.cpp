#include "render/mesh_pass.h"

#include <glm/gtc/type_ptr.hpp>

#include "render/line_quads.h"
#include "render/shapes.h"

namespace gd {

namespace {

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

// The generated shapes in MeshId order, from RingOuter on.
std::vector<Primitive> make_shapes() {
  std::vector<Primitive> s;
  for (float r : kRingRadius) s.push_back(make_torus(r, kRingTube, 128, 12));
  for (float r : kRingRadius) s.push_back(make_torus(r, kHaloTube, 128, 12));
  s.push_back(make_cylinder(16));
  s.push_back(make_cone(24));
  s.push_back(make_sphere(10, 16));
  return s;
}

}  // namespace

MeshPass::MeshPass(const Model& model) {
  {
    const std::vector<Primitive> shapes = make_shapes();
    std::vector<const Primitive*> parts;
    for (const Primitive& p : shapes) parts.push_back(&p);
    buffers_.emplace_back(parts, MeshLayout{});
  }
  for (const Image& img : model.images) textures_.push_back(upload_texture(img));
  // One buffer per layout the model uses (usually one for the whole model).
  std::vector<std::vector<const Primitive*>> groups;
  std::vector<MeshLayout> layouts;
  for (const Primitive& p : model.primitives) {
    const MeshLayout l = layout_of(p);
    std::size_t g = 0;
    while (g < layouts.size() && !(layouts[g] == l)) ++g;
    if (g == layouts.size()) {
      layouts.push_back(l);
      groups.emplace_back();
    }
    const GLuint tex = p.image >= 0 && p.image < static_cast<int>(textures_.size())
                           ? textures_[static_cast<std::size_t>(p.image)]
                           : 0;
    model_parts_.push_back({1 + g, groups[g].size(), p.base_color, tex, p.double_sided});
    groups[g].push_back(&p);
  }
  for (std::size_t g = 0; g < groups.size(); ++g) buffers_.emplace_back(groups[g], layouts[g]);

  // Lines use the plain layout (position, normal), so they share the shapes' vertex code too.
  glGenVertexArrays(1, &line_vao_);
  glGenBuffers(1, &line_vbo_);
  glGenBuffers(1, &line_ibo_);
  glBindVertexArray(line_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, line_vbo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, line_ibo_);  // the VAO's: tubes are indexed
  const GLsizei stride = MeshLayout{}.stride();
  glEnableVertexAttribArray(kAttribPosition);
  glVertexAttribPointer(kAttribPosition, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  glEnableVertexAttribArray(kAttribNormal);
  glVertexAttribPointer(kAttribNormal, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindVertexArray(0);
}

MeshPass::~MeshPass() {
  for (GLuint t : textures_) glDeleteTextures(1, &t);
  glDeleteBuffers(1, &line_vbo_);
  glDeleteBuffers(1, &line_ibo_);
  glDeleteVertexArrays(1, &line_vao_);
}

MeshProgram& MeshPass::use(MeshLayout layout) {
  MeshProgram& p = programs_.get(layout);
  if (&p != program_) {
    glUseProgram(p.program.id());
    program_ = &p;
  }
  if (p.frame != frame_number_) {  // first use in this draw(): the frame's view and light
    p.frame = frame_number_;
    const glm::mat4 vp = frame_->proj * frame_->view;
    glUniformMatrix4fv(p.view_proj, 1, GL_FALSE, glm::value_ptr(vp));
    glUniform3fv(p.light_dir, 1, glm::value_ptr(glm::normalize(frame_->light_dir)));
    if (p.texture >= 0) glUniform1i(p.texture, 0);
    glUniform1f(p.min_alpha, translucent_ ? 0.0f : 1.0f);
    glUniform1i(p.unlit, unlit_);
  }
  return p;
}

void MeshPass::set_culling(bool on, GLenum front) {
  if (on != cull_) {
    if (on) glEnable(GL_CULL_FACE);
    else glDisable(GL_CULL_FACE);
    cull_ = on;
  }
  if (on && front != front_) {
    glFrontFace(front);
    front_ = front;
  }
}

void MeshPass::draw_item(const DrawItem& item, bool translucent) {
  const glm::mat3 linear(item.model);
  const glm::mat3 nm = glm::transpose(glm::inverse(linear));
  // A mirroring matrix (det < 0) turns counter-clockwise front faces clockwise on screen.
  const GLenum front = glm::determinant(linear) < 0.0f ? GL_CW : GL_CCW;
  const auto draw_range = [&](std::size_t buffer, std::size_t range, const glm::vec4& color,
                              bool cull, GLenum face) {
    const MeshBuffer& b = buffers_[buffer];
    const MeshProgram& p = use(b.layout());
    glUniformMatrix4fv(p.model, 1, GL_FALSE, glm::value_ptr(item.model));
    if (p.normal_matrix >= 0) glUniformMatrix3fv(p.normal_matrix, 1, GL_FALSE, glm::value_ptr(nm));
    glUniform4fv(p.color, 1, glm::value_ptr(color));
    set_culling(cull, face);
    if (&b != bound_) {
      b.bind();
      bound_ = &b;
    }
    b.draw(range);
  };
  if (item.mesh != MeshId::Model) {
    // A halo shows only its far half: the glow around its ring's tube, not a tint over the
    // ring, whose own colour names its gimbal (the inner ring read as green under the yellow).
    const bool halo = item.mesh == MeshId::HaloOuter || item.mesh == MeshId::HaloMiddle ||
                      item.mesh == MeshId::HaloInner;
    if (translucent && halo)
      draw_range(0, static_cast<std::size_t>(item.mesh) - 1, item.color, true,
                 front == GL_CCW ? GL_CW : GL_CCW);  // the front faces culled
    else draw_range(0, static_cast<std::size_t>(item.mesh) - 1, item.color, !translucent, front);
    return;
  }
  for (const Part& part : model_parts_) {
    if (part.texture != 0) glBindTexture(GL_TEXTURE_2D, part.texture);
    draw_range(part.buffer, part.range, part.base_color * item.color,
               !translucent && !part.double_sided, front);
  }
}

void MeshPass::begin(const FrameData& frame, bool translucent, bool unlit) {
  frame_ = &frame;
  translucent_ = translucent;
  unlit_ = unlit;
  ++frame_number_;
  program_ = nullptr;
  bound_ = nullptr;
}

void MeshPass::draw_lines(const FrameData& frame) {
  if (frame.lines.empty()) return;
  begin(frame, false, true);
  if (const float px = line_width_px(frame.height); px > 1.0f) {
    draw_wide_lines(frame, px);
    return;
  }
  line_data_.clear();
  for (const LineVertex& v : frame.lines)
    line_data_.insert(line_data_.end(), {v.position.x, v.position.y, v.position.z, 0, 1, 0});
  glBindVertexArray(line_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, line_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(line_data_.size() * sizeof(float)),
               line_data_.data(), GL_STREAM_DRAW);
  const MeshProgram& p = use(MeshLayout{});
  const glm::mat4 id(1.0f);
  glUniformMatrix4fv(p.model, 1, GL_FALSE, glm::value_ptr(id));
  // One draw per run of segments of one colour (each segment is one colour), in the frame's order.
  const std::size_t n = frame.lines.size() / 2 * 2;
  for (std::size_t first = 0; first < n;) {
    const glm::vec4& c = frame.lines[first].color;
    std::size_t end = first + 2;
    while (end < n && frame.lines[end].color == c && frame.lines[end + 1].color == c) end += 2;
    glUniform4fv(p.color, 1, glm::value_ptr(c));
    glDrawArrays(GL_LINES, static_cast<GLint>(first), static_cast<GLsizei>(end - first));
    first = end;
  }
  glBindVertexArray(0);
}

// Core GL draws lines one pixel wide: wider ones are quads, made on screen and drawn with a
// view-projection of identity, one draw per run of one colour as in draw_lines.
void MeshPass::draw_wide_lines(const FrameData& frame, float px) {
  const glm::mat4 vp = frame.proj * frame.view;
  line_data_.clear();
  std::vector<std::pair<size_t, glm::vec4>> runs;  // first vertex of each colour's run
  const std::size_t n = frame.lines.size() / 2 * 2;
  glm::vec3 quad[6];
  for (std::size_t i = 0; i < n; i += 2) {
    if (!segment_quad(frame.lines[i].position, frame.lines[i + 1].position, vp, frame.width,
                      frame.height, px, quad))
      continue;
    const glm::vec4& c = frame.lines[i].color;
    if (runs.empty() || runs.back().second != c) runs.push_back({line_data_.size() / 6, c});
    for (const glm::vec3& q : quad) line_data_.insert(line_data_.end(), {q.x, q.y, q.z, 0, 1, 0});
  }
  if (line_data_.empty()) return;
  glBindVertexArray(line_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, line_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(line_data_.size() * sizeof(float)),
               line_data_.data(), GL_STREAM_DRAW);
  MeshProgram& p = use(MeshLayout{});
  const glm::mat4 id(1.0f);
  glUniformMatrix4fv(p.view_proj, 1, GL_FALSE, glm::value_ptr(id));
  glUniformMatrix4fv(p.model, 1, GL_FALSE, glm::value_ptr(id));
  const std::size_t vertices = line_data_.size() / 6;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const std::size_t first = runs[r].first,
                      end = r + 1 < runs.size() ? runs[r + 1].first : vertices;
    glUniform4fv(p.color, 1, glm::value_ptr(runs[r].second));
    glDrawArrays(GL_TRIANGLES, static_cast<GLint>(first), static_cast<GLsizei>(end - first));
  }
  glBindVertexArray(0);
  p.frame = 0;  // its view-projection is the identity now: the next use sets the frame's again
}

// Each trail is one tube, meshed in world space and drawn in one call (a rod and a ball a
// segment made thousands of small draws a frame).
void MeshPass::draw_tubes(const FrameData& frame, bool translucent) {
  constexpr int kTubeSides = 16;  // as the cylinder of the axles
  for (const Tube& t : frame.tubes) {
    if ((t.color.a < 1.0f) != translucent) continue;
    const Primitive tube = make_tube(t.points, t.radius, kTubeSides);
    if (tube.indices.empty()) continue;
    line_data_.clear();
    for (const Vertex& v : tube.vertices)
      line_data_.insert(line_data_.end(), {v.position.x, v.position.y, v.position.z, v.normal.x,
                                           v.normal.y, v.normal.z});
    glBindVertexArray(line_vao_);
    bound_ = nullptr;
    glBindBuffer(GL_ARRAY_BUFFER, line_vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(line_data_.size() * sizeof(float)),
                 line_data_.data(), GL_STREAM_DRAW);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(tube.indices.size() * sizeof(std::uint32_t)),
                 tube.indices.data(), GL_STREAM_DRAW);
    const MeshProgram& p = use(MeshLayout{});
    const glm::mat4 id(1.0f);
    const glm::mat3 nm(1.0f);
    glUniformMatrix4fv(p.model, 1, GL_FALSE, glm::value_ptr(id));
    if (p.normal_matrix >= 0) glUniformMatrix3fv(p.normal_matrix, 1, GL_FALSE, glm::value_ptr(nm));
    glUniform4fv(p.color, 1, glm::value_ptr(t.color));
    set_culling(false, GL_CCW);  // open ends: the inside may show
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(tube.indices.size()), GL_UNSIGNED_INT,
                   nullptr);
  }
}

void MeshPass::draw(const FrameData& frame, bool translucent) {
  begin(frame, translucent, false);
  glActiveTexture(GL_TEXTURE0);
  for (const DrawItem& item : frame.items)
    if ((item.color.a < 1.0f) == translucent) draw_item(item, translucent);
  draw_tubes(frame, translucent);
  set_culling(false, GL_CCW);
  glFrontFace(GL_CCW);
  front_ = GL_CCW;
}

}  // namespace gd
