// Primitives uploaded to GL: several that share a MeshLayout packed into one interleaved vertex
// buffer and one 32-bit index buffer behind one VAO, each drawn by its range.
#pragma once

#include <cstddef>
#include <vector>

#include <glad/gl.h>

#include "asset/model.h"
#include "render/mesh_programs.h"

namespace gd {

// The attributes `p` needs in GL: normals unless flat, colours only if some vertex is not white
// (white multiplies nothing), uvs only with a texture.
MeshLayout layout_of(const Primitive& p);

class MeshBuffer {
 public:
  // Uploads the attributes of `layout` of every part (each needs no more than `layout` has).
  MeshBuffer(const std::vector<const Primitive*>& parts, MeshLayout layout);
  ~MeshBuffer();
  MeshBuffer(MeshBuffer&& o) noexcept;
  MeshBuffer& operator=(MeshBuffer&&) = delete;
  MeshBuffer(const MeshBuffer&) = delete;
  MeshBuffer& operator=(const MeshBuffer&) = delete;

  MeshLayout layout() const { return layout_; }
  void bind() const { glBindVertexArray(vao_); }
  void draw(std::size_t part) const;  // needs bind() first

 private:
  struct Range {
    GLsizei count;
    std::size_t first_index;
  };
  MeshLayout layout_;
  GLuint vao_ = 0, vbo_ = 0, ibo_ = 0;
  std::vector<Range> ranges_;
};

// A mesh whose data changes every frame (the trail tubes): one VAO with the Vertex layout of
// GpuMesh, its buffers refilled by each draw.
class StreamMesh {
 public:
  StreamMesh();
  ~StreamMesh();
  StreamMesh(const StreamMesh&) = delete;
  StreamMesh& operator=(const StreamMesh&) = delete;

  void draw(const Primitive& p);  // uploads p's vertices and indices, draws its triangles

 private:
  GLuint vao_ = 0, vbo_ = 0, ibo_ = 0;
};

}  // namespace gd
