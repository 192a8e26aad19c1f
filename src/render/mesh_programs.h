// The lit mesh shader (shaders/mesh.vert, mesh.frag) in the variants a scene needs, each compiled
// the first time something is drawn with it: a process that never draws a textured or unlit-normal
// mesh never compiles (or, on llvmpipe, JIT-compiles) those variants.
#pragma once

#include <array>
#include <memory>

#include <glad/gl.h>

#include "render/shader_program.h"

namespace gd {

// Which vertex attributes a mesh has in GL, which is also which shader variant draws it.
struct MeshLayout {
  bool normals = true;  // false: no NORMAL, flat-shaded from the face (FLAT_NORMALS)
  bool colors = false;  // COLOR_0 (VERTEX_COLOR)
  bool uvs = false;     // TEXCOORD_0 and a base colour texture (TEXTURED)

  int key() const { return (normals ? 1 : 0) | (colors ? 2 : 0) | (uvs ? 4 : 0); }
  GLsizei stride() const;  // interleaved bytes per vertex: position, then the others present
  bool operator==(const MeshLayout& o) const { return key() == o.key(); }
};

struct MeshProgram {
  MeshProgram(MeshLayout layout, const std::string& defines);
  ShaderProgram program;
  GLint view_proj, model, normal_matrix, color, texture, light_dir, min_alpha, unlit;  // -1: none
  unsigned frame = 0;  // the frame whose view and light this program was last given
};

class MeshPrograms {
 public:
  MeshProgram& get(MeshLayout layout);  // compiles it on first use; throws RenderError

 private:
  std::array<std::unique_ptr<MeshProgram>, 8> programs_;
};

}  // namespace gd
