in vec4 v_color;
out vec4 o_color;

// Opaque: drawn without blending, and alpha 1 keeps the image opaque (see mesh.frag).
void main() { o_color = vec4(v_color.rgb, 1.0); }
