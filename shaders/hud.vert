// HUD text and panels in pixels, origin top left.
layout(location = 0) in vec2 a_position;
layout(location = 2) in vec4 a_color;
layout(location = 3) in vec2 a_uv;

uniform vec2 u_screen;  // framebuffer size in pixels

out vec4 v_color;
out vec2 v_uv;

void main() {
  v_color = a_color;
  v_uv = a_uv;
  vec2 ndc = vec2(a_position.x / u_screen.x * 2.0 - 1.0, 1.0 - a_position.y / u_screen.y * 2.0);
  gl_Position = vec4(ndc, 0.0, 1.0);
}
