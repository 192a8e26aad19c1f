in vec4 v_color;
in vec2 v_uv;

uniform sampler2D u_font;  // single channel coverage; one texel block is solid for panels

out vec4 o_color;

void main() { o_color = vec4(v_color.rgb, v_color.a * texture(u_font, v_uv).r); }
