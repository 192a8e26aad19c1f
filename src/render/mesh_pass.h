// The lit meshes of a frame: the model's parts and the generated shapes (rings, halos, axles,
// arrows), uploaded once, drawn per DrawItem with the shader variant each mesh needs.
#pragma once

#include <memory>
#include <vector>

#include "asset/model.h"
#include "render/frame_data.h"
#include "render/gpu_mesh.h"
#include "render/mesh_programs.h"

namespace gd {

class MeshPass {
 public:
  // Uploads the model (its images as textures) and the shapes. Needs a current context.
  explicit MeshPass(const Model& model);
  ~MeshPass();
  MeshPass(const MeshPass&) = delete;
  MeshPass& operator=(const MeshPass&) = delete;

  // Draws the opaque items (alpha 1) or the translucent ones of `frame`, in their order, with the
  // depth and blend state the caller set. Opaque items cull back faces (unless the model's
  // material is double-sided); translucent ones show both sides. Leaves culling off.
  void draw(const FrameData& frame, bool translucent);
  // The frame's lines (grid, world axes), unlit, with the opaque pass's state: the same program
  // and, on llvmpipe, the same compiled fragment code as the opaque meshes.
  void draw_lines(const FrameData& frame);

 private:
  struct Part {
    std::size_t buffer;  // index into buffers_
    std::size_t range;   // part within that buffer
    glm::vec4 base_color;
    GLuint texture;
    bool double_sided;
  };
  MeshProgram& use(MeshLayout layout);
  void begin(const FrameData& frame, bool translucent, bool unlit);
  void set_culling(bool on, GLenum front);
  void draw_item(const DrawItem& item, bool translucent);
  void draw_tubes(const FrameData& frame, bool translucent);
  void draw_wide_lines(const FrameData& frame, float px);

  MeshPrograms programs_;
  std::vector<MeshBuffer> buffers_;  // [0]: the shapes, by MeshId - 1; then the model's layouts
  std::vector<Part> model_parts_;    // in the model's order
  std::vector<GLuint> textures_;
  // Streamed each frame: lines (position and an unused normal per vertex), and the trails' tubes
  // (position and normal, indexed by line_ibo_).
  GLuint line_vao_ = 0, line_vbo_ = 0, line_ibo_ = 0;
  std::vector<float> line_data_;

  // Per draw() call: what is bound, so that nothing is set twice.
  const FrameData* frame_ = nullptr;
  bool translucent_ = false;
  bool unlit_ = false;
  unsigned frame_number_ = 0;
  const MeshProgram* program_ = nullptr;
  const MeshBuffer* bound_ = nullptr;
  bool cull_ = false;
  GLenum front_ = GL_CCW;
};

}  // namespace gd
