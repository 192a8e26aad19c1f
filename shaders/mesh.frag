in vec3 v_normal;
in vec4 v_color;
in vec2 v_uv;

uniform vec4 u_color;       // material base colour times the item's tint
uniform bool u_textured;
uniform sampler2D u_texture;
uniform vec3 u_light_dir;   // towards the light, world space, unit length

out vec4 o_color;

void main() {
  vec3 n = normalize(v_normal);
  // Two-sided: models with inconsistent winding still shade the side we see.
  if (!gl_FrontFacing) n = -n;
  vec4 base = u_color * v_color;
  if (u_textured) base *= texture(u_texture, v_uv);
  float diffuse = max(dot(n, u_light_dir), 0.0);
  float sky = 0.5 + 0.5 * n.y;  // a little more light from above than below
  // A fill from below keeps an underside readable on a projector (the belly, nose-up or rolled).
  float fill = max(-n.y, 0.0);
  vec3 lit = base.rgb * (0.42 + 0.10 * sky + 0.55 * diffuse + 0.25 * fill);
  o_color = vec4(lit, base.a);
}
