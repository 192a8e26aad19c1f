// GLSL sources from shaders/, embedded at build time (cmake/EmbedShaders.cmake). They carry no
// #version line: ShaderProgram prepends it.
#pragma once

namespace gd::shaders {
extern const char* const mesh_vert;
extern const char* const mesh_frag;
extern const char* const hud_vert;
extern const char* const hud_frag;
}  // namespace gd::shaders
