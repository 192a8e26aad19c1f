// Lit meshes (the model, rings, axles and arrows) and unlit lines (grid, world axes). C++ prepends
// the version line ("#version 330 core", or "#version 300 es" and precisions for WebGL 2) and the
// variant's defines (render/mesh_programs.cpp): each attribute and varying exists only in the
// variants that use it, because llvmpipe sets up and interpolates every varying of every triangle.
//   FLAT_NORMALS  no normal attribute: the fragment shader takes the face's own normal
//   VERTEX_COLOR  COLOR_0 multiplies the base colour
//   TEXTURED      TEXCOORD_0 and the base colour texture
layout(location = 0) in vec3 a_position;
#ifndef FLAT_NORMALS
layout(location = 1) in vec3 a_normal;
#endif
#ifdef VERTEX_COLOR
layout(location = 2) in vec4 a_color;
#endif
#ifdef TEXTURED
layout(location = 3) in vec2 a_uv;
#endif

uniform mat4 u_view_proj;
uniform mat4 u_model;
#ifdef FLAT_NORMALS
out vec3 v_world;
#else
uniform mat3 u_normal_matrix;  // inverse transpose of u_model's 3x3: right under skew and scale
out vec3 v_normal;
#endif
#ifdef VERTEX_COLOR
out vec4 v_color;
#endif
#ifdef TEXTURED
out vec2 v_uv;
#endif

void main() {
#ifdef FLAT_NORMALS
  v_world = (u_model * vec4(a_position, 1.0)).xyz;
#else
  v_normal = u_normal_matrix * a_normal;
#endif
#ifdef VERTEX_COLOR
  v_color = a_color;
#endif
#ifdef TEXTURED
  v_uv = a_uv;
#endif
  gl_Position = u_view_proj * u_model * vec4(a_position, 1.0);
}
