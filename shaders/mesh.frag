// See mesh.vert for the variants.
#ifdef FLAT_NORMALS
in vec3 v_world;
#else
in vec3 v_normal;
#endif
#ifdef VERTEX_COLOR
in vec4 v_color;
#endif
#ifdef TEXTURED
in vec2 v_uv;
uniform sampler2D u_texture;
#endif

uniform vec4 u_color;       // material base colour times the item's tint
uniform vec3 u_light_dir;   // towards the light, world space, unit length
// 1 in the opaque pass: the image stays opaque whatever the material's alpha, and writing all four
// channels lets llvmpipe store a fragment without reading the pixel first (a colour mask would not).
uniform float u_min_alpha;
// The grid and world axes are drawn with this program too, unlit (the plain colour), so a frame
// needs one program fewer to compile: on llvmpipe each one costs JIT time at the first frame.
uniform bool u_unlit;

out vec4 o_color;

void main() {
#ifdef FLAT_NORMALS
  // glTF: without normals a primitive is flat-shaded. The screen-space derivatives of the world
  // position span the triangle's plane, and this cross product of them faces the viewer, front or
  // back face alike, as the two-sided flip below does for given normals.
  vec3 n = normalize(cross(dFdx(v_world), dFdy(v_world)));
#else
  vec3 n = normalize(v_normal);
  // Two-sided: double-sided materials and translucent items show their back faces too.
  if (!gl_FrontFacing) n = -n;
#endif
  vec4 base = u_color;
#ifdef VERTEX_COLOR
  base *= v_color;
#endif
#ifdef TEXTURED
  base *= texture(u_texture, v_uv);
#endif
  float diffuse = max(dot(n, u_light_dir), 0.0);
  float sky = 0.5 + 0.5 * n.y;  // a little more light from above than below
  // A fill from below keeps an underside readable on a projector (the belly, nose-up or rolled).
  float fill = max(-n.y, 0.0);
  vec3 lit = u_unlit ? base.rgb : base.rgb * (0.42 + 0.10 * sky + 0.55 * diffuse + 0.25 * fill);
  o_color = vec4(lit, max(base.a, u_min_alpha));
}
