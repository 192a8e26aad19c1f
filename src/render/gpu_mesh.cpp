#include "render/gpu_mesh.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "render/shader_program.h"

namespace gd {

MeshLayout layout_of(const Primitive& p) {
  MeshLayout l;
  l.normals = !p.flat_normals;
  for (const Vertex& v : p.vertices) {
    if (v.color != glm::vec4(1.0f)) {
      l.colors = true;
      break;
    }
  }
  l.uvs = p.image >= 0;
  return l;
}

namespace {

// Writes the layout's attributes of `vertices` interleaved at `out`; returns the end.
float* put_vertices(const std::vector<Vertex>& vertices, MeshLayout l, float* out) {
  for (const Vertex& v : vertices) {
    out = std::copy(&v.position.x, &v.position.x + 3, out);
    if (l.normals) out = std::copy(&v.normal.x, &v.normal.x + 3, out);
    if (l.colors) out = std::copy(&v.color.x, &v.color.x + 4, out);
    if (l.uvs) out = std::copy(&v.uv.x, &v.uv.x + 2, out);
  }
  return out;
}

// glBufferData without a staging copy: the data is written straight into GL's storage.
template <typename Fill>
void fill_buffer(GLenum target, std::size_t bytes, Fill fill) {
  glBufferData(target, static_cast<GLsizeiptr>(bytes), nullptr, GL_STATIC_DRAW);
  if (bytes == 0) return;
  void* p = glMapBufferRange(target, 0, static_cast<GLsizeiptr>(bytes),
                             GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT);
  if (p == nullptr) throw RenderError("cannot map a vertex or index buffer (out of memory?)");
  fill(p);
  glUnmapBuffer(target);
}

}  // namespace

MeshBuffer::MeshBuffer(const std::vector<const Primitive*>& parts, MeshLayout layout)
    : layout_(layout) {
  std::size_t vertices = 0, indices = 0;
  for (const Primitive* p : parts) {
    ranges_.push_back({static_cast<GLsizei>(p->indices.size()), indices});
    vertices += p->vertices.size();
    indices += p->indices.size();
  }
  const auto stride = static_cast<std::size_t>(layout.stride());
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glGenBuffers(1, &ibo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  fill_buffer(GL_ARRAY_BUFFER, vertices * stride, [&](void* dst) {
    float* out = static_cast<float*>(dst);
    for (const Primitive* p : parts) out = put_vertices(p->vertices, layout, out);
  });
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
  // Each part's indices are offset by the vertices before it here, once, so that a draw is a plain
  // glDrawElements: WebGL 2 (OpenGL ES 3.0) has no glDrawElementsBaseVertex.
  fill_buffer(GL_ELEMENT_ARRAY_BUFFER, indices * sizeof(std::uint32_t), [&](void* dst) {
    auto* out = static_cast<std::uint32_t*>(dst);
    std::uint32_t base = 0;
    for (const Primitive* p : parts) {
      out = std::transform(p->indices.begin(), p->indices.end(), out,
                           [base](std::uint32_t i) { return i + base; });
      base += static_cast<std::uint32_t>(p->vertices.size());
    }
  });
  std::size_t offset = 0;
  const auto attrib = [&](GLuint loc, GLint n) {
    glEnableVertexAttribArray(loc);
    glVertexAttribPointer(loc, n, GL_FLOAT, GL_FALSE, layout.stride(),
                          reinterpret_cast<const void*>(offset));
    offset += sizeof(float) * static_cast<std::size_t>(n);
  };
  attrib(kAttribPosition, 3);
  if (layout.normals) attrib(kAttribNormal, 3);
  if (layout.colors) attrib(kAttribColor, 4);
  if (layout.uvs) attrib(kAttribUv, 2);
  glBindVertexArray(0);
}

MeshBuffer::MeshBuffer(MeshBuffer&& o) noexcept
    : layout_(o.layout_), vao_(o.vao_), vbo_(o.vbo_), ibo_(o.ibo_), ranges_(std::move(o.ranges_)) {
  o.vao_ = o.vbo_ = o.ibo_ = 0;
}

MeshBuffer::~MeshBuffer() {
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (ibo_) glDeleteBuffers(1, &ibo_);
}

void MeshBuffer::draw(std::size_t part) const {
  const Range& r = ranges_[part];
  glDrawElements(GL_TRIANGLES, r.count, GL_UNSIGNED_INT,
                 reinterpret_cast<const void*>(r.first_index * sizeof(std::uint32_t)));
}

}  // namespace gd
