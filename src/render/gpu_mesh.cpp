#include "render/gpu_mesh.h"

#include <cstddef>

#include "render/shader_program.h"

namespace gd {

namespace {

// Binds a new VAO with its two buffers and Vertex's attribute layout; leaves the VAO bound.
void make_vertex_array(GLuint& vao, GLuint& vbo, GLuint& ibo) {
  glGenVertexArrays(1, &vao);
  glGenBuffers(1, &vbo);
  glGenBuffers(1, &ibo);
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
  const auto attrib = [](GLuint loc, GLint n, size_t offset) {
    glEnableVertexAttribArray(loc);
    glVertexAttribPointer(loc, n, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offset));
  };
  attrib(kAttribPosition, 3, offsetof(Vertex, position));
  attrib(kAttribNormal, 3, offsetof(Vertex, normal));
  attrib(kAttribColor, 4, offsetof(Vertex, color));
  attrib(kAttribUv, 2, offsetof(Vertex, uv));
}

// Fills the bound VAO's buffers with p.
void upload(const Primitive& p, GLenum usage) {
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(p.vertices.size() * sizeof(Vertex)),
               p.vertices.data(), usage);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(p.indices.size() * sizeof(std::uint32_t)), p.indices.data(),
               usage);
}

}  // namespace

GpuMesh::GpuMesh(const Primitive& p) : count_(static_cast<GLsizei>(p.indices.size())) {
  make_vertex_array(vao_, vbo_, ibo_);
  upload(p, GL_STATIC_DRAW);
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

StreamMesh::StreamMesh() {
  make_vertex_array(vao_, vbo_, ibo_);
  glBindVertexArray(0);
}

StreamMesh::~StreamMesh() {
  glDeleteVertexArrays(1, &vao_);
  glDeleteBuffers(1, &vbo_);
  glDeleteBuffers(1, &ibo_);
}

void StreamMesh::draw(const Primitive& p) {
  if (p.indices.empty()) return;
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);  // GL_ELEMENT_ARRAY_BUFFER is the VAO's own
  upload(p, GL_STREAM_DRAW);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(p.indices.size()), GL_UNSIGNED_INT, nullptr);
}

}  // namespace gd
