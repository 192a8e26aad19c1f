#include "render/shader_program.h"

#include <vector>

namespace gd {

namespace {

// The one line the two targets' GLSL differs in: desktop GL 3.3 core, or WebGL 2 (GLSL ES 3.00,
// where a fragment shader has no default float precision). The web build defines
// GIMBAL_GLSL_ES (src/web/CMakeLists.txt).
#ifdef GIMBAL_GLSL_ES
constexpr const char* kVersion = "#version 300 es\nprecision highp float;\nprecision highp int;\n";
#else
constexpr const char* kVersion = "#version 330 core\n";
#endif

std::string shader_log(GLuint shader) {
  GLint len = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
  std::vector<char> log(static_cast<size_t>(len > 1 ? len : 1), '\0');
  glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
  return log.data();
}

GLuint compile(const std::string& name, GLenum stage, const char* source,
               const std::string& defines) {
  const GLuint s = glCreateShader(stage);
  const char* parts[3] = {kVersion, defines.c_str(), source};
  glShaderSource(s, 3, parts, nullptr);
  glCompileShader(s);
  GLint ok = GL_FALSE;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = shader_log(s);
    glDeleteShader(s);
    throw RenderError("shader '" + name + (stage == GL_VERTEX_SHADER ? ".vert" : ".frag") +
                      "' failed to compile:\n" + log);
  }
  return s;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::string& name, const char* vertex_source,
                             const char* fragment_source, const std::string& defines)
    : name_(name) {
  const GLuint vs = compile(name, GL_VERTEX_SHADER, vertex_source, defines);
  GLuint fs = 0;
  try {
    fs = compile(name, GL_FRAGMENT_SHADER, fragment_source, defines);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint len = 0;
    glGetProgramiv(program_, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(static_cast<size_t>(len > 1 ? len : 1), '\0');
    glGetProgramInfoLog(program_, static_cast<GLsizei>(log.size()), nullptr, log.data());
    glDeleteProgram(program_);
    throw RenderError("shader program '" + name + "' failed to link:\n" + std::string(log.data()));
  }
}

ShaderProgram::~ShaderProgram() {
  if (program_) glDeleteProgram(program_);
}

GLint ShaderProgram::uniform(const char* name) const {
  const GLint loc = glGetUniformLocation(program_, name);
  if (loc < 0) throw RenderError("shader program '" + name_ + "' has no uniform '" + name + "'");
  return loc;
}

}  // namespace gd
