#include "render/gpu_mesh.h"

#include <cstddef>

#include "render/shader_program.h"

namespace gd {

GpuMesh::GpuMesh(const Primitive& p) : count_(static_cast<GLsizei>(p.indices.size())) {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glGenBuffers(1, &ibo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(p.vertices.size() * sizeof(Vertex)),
               p.vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(p.indices.size() * sizeof(std::uint32_t)), p.indices.data(),
               GL_STATIC_DRAW);
  const auto attrib = [](GLuint loc, GLint n, size_t offset) {
    glEnableVertexAttribArray(loc);
    glVertexAttribPointer(loc, n, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offset));
  };
  attrib(kAttribPosition, 3, offsetof(Vertex, position));
  attrib(kAttribNormal, 3, offsetof(Vertex, normal));
  attrib(kAttribColor, 4, offsetof(Vertex, color));
  attrib(kAttribUv, 2, offsetof(Vertex, uv));
  glBindVertexArray(0);
}

GpuMesh::GpuMesh(GpuMesh&& o) noexcept : vao_(o.vao_), vbo_(o.vbo_), ibo_(o.ibo_), count_(o.count_) {
  o.vao_ = o.vbo_ = o.ibo_ = 0;
  o.count_ = 0;
}

GpuMesh::~GpuMesh() {
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (ibo_) glDeleteBuffers(1, &ibo_);
}

void GpuMesh::draw() const {
  glBindVertexArray(vao_);
  glDrawElements(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr);
}

}  // namespace gd
