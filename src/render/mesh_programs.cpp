#include "render/mesh_programs.h"

#include <string>

#include "render/shader_sources.h"

namespace gd {

GLsizei MeshLayout::stride() const {
  return static_cast<GLsizei>(sizeof(float) *
                              (3 + (normals ? 3 : 0) + (colors ? 4 : 0) + (uvs ? 2 : 0)));
}

namespace {

std::string defines_for(MeshLayout l) {
  std::string d;
  if (!l.normals) d += "#define FLAT_NORMALS 1\n";
  if (l.colors) d += "#define VERTEX_COLOR 1\n";
  if (l.uvs) d += "#define TEXTURED 1\n";
  return d;
}

}  // namespace

MeshProgram::MeshProgram(MeshLayout layout, const std::string& defines)
    : program("mesh", shaders::mesh_vert, shaders::mesh_frag, defines),
      view_proj(program.uniform("u_view_proj")),
      model(program.uniform("u_model")),
      normal_matrix(layout.normals ? program.uniform("u_normal_matrix") : -1),
      color(program.uniform("u_color")),
      texture(layout.uvs ? program.uniform("u_texture") : -1),
      light_dir(program.uniform("u_light_dir")),
      min_alpha(program.uniform("u_min_alpha")),
      unlit(program.uniform("u_unlit")) {}

MeshProgram& MeshPrograms::get(MeshLayout layout) {
  std::unique_ptr<MeshProgram>& p = programs_[static_cast<std::size_t>(layout.key())];
  if (!p) p = std::make_unique<MeshProgram>(layout, defines_for(layout));
  return *p;
}

}  // namespace gd
