// A Primitive uploaded to GL: one VAO with interleaved Vertex data and 32-bit indices.
#pragma once

#include <glad/gl.h>

#include "asset/model.h"

namespace gd {

class GpuMesh {
 public:
  explicit GpuMesh(const Primitive& p);
  ~GpuMesh();
  GpuMesh(GpuMesh&& o) noexcept;
  GpuMesh& operator=(GpuMesh&&) = delete;
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;

  void draw() const;  // binds its VAO and draws its triangles

 private:
  GLuint vao_ = 0, vbo_ = 0, ibo_ = 0;
  GLsizei count_ = 0;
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
